"""`gcstream convert SNAPSHOT --to nemo|csv|gadget`: what each output holds, against the
snapshot read with h5py.

Usage: PYTHON test_convert.py GCSTREAM_EXE   (PYTHON: the venv of tools/setup)

- gadget: gcstream's own IC file and a GADGET-2-style file of another code (float32,
  masses in the MassTable, no Softening) rewritten and read back: equal values;
- csv: the table's columns equal the snapshot's values (17 digits: the same doubles);
- nemo: NEMO's ASCII format for `atos options=mass,pos,vel`: counts, time, masses * G,
  positions and velocities;
- an existing output is refused without --force and left as it was.
"""
import os
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

from small_run import write_inputs

G = 4.300917e-6  # kpc (km/s)^2 / Msun
MSUN_G = 1.988409870698051e33


def snapshot_values(path):
    """Particles by type then file order, in kpc, km/s, Msun."""
    cols = {k: [] for k in ("id", "type", "pos", "vel", "mass", "eps")}
    with h5py.File(path, "r") as f:
        unit_mass = float(f["Units"].attrs["UnitMass_in_g"]) / MSUN_G if "Units" in f else 1.0
        table = f["Header"].attrs["MassTable"]
        time = float(f["Header"].attrs["Time"])
        for t in range(6):
            if f"PartType{t}" not in f:
                continue
            g = f[f"PartType{t}"]
            n = g["ParticleIDs"].shape[0]
            cols["id"].append(g["ParticleIDs"][()].astype(np.uint64))
            cols["type"].append(np.full(n, t))
            cols["pos"].append(g["Coordinates"][()].astype(float))
            cols["vel"].append(g["Velocities"][()].astype(float))
            m = g["Masses"][()].astype(float) if "Masses" in g else np.full(n, table[t])
            cols["mass"].append(m * unit_mass)
            cols["eps"].append(g["Softening"][()] if "Softening" in g else np.zeros(n))
    out = {k: np.concatenate(v) for k, v in cols.items()}
    out["time"] = time
    return out


class Convert(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="gcstream-convert-")
        cls.dir = cls.tmp.name
        cls.exe = sys.argv[1]
        write_inputs(cls.exe, cls.dir, run=False)
        cls.ic = os.path.join(cls.dir, "ic.hdf5")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def convert(self, *args):
        r = subprocess.run([self.exe, "convert", *args], capture_output=True, text=True, timeout=120)
        return r.returncode, r.stdout, r.stderr

    def test_gadget_round_trip(self):
        out = os.path.join(self.dir, "ic.gadget4.hdf5")
        rc, _, err = self.convert(self.ic, "--to", "gadget")
        self.assertEqual(rc, 0, err)
        a, b = snapshot_values(self.ic), snapshot_values(out)
        for key in ("id", "type", "pos", "vel", "eps"):
            np.testing.assert_array_equal(a[key], b[key], key)
        np.testing.assert_allclose(b["mass"], a["mass"], rtol=2.3e-16, atol=0)  # 1e10 Msun: one ulp
        self.assertEqual(a["time"], b["time"])

    def test_gadget_from_another_code(self):
        other = os.path.join(self.dir, "gadget2.hdf5")
        rng = np.random.default_rng(3)
        with h5py.File(other, "w") as f:
            h = f.create_group("Header")
            h.attrs["NumPart_ThisFile"] = np.array([0, 5, 0, 0, 0, 0], dtype=np.int32)
            h.attrs["MassTable"] = np.array([0, 1e-4, 0, 0, 0, 0])
            h.attrs["Time"] = 0.25
            u = f.create_group("Units")
            u.attrs["UnitLength_in_cm"] = 3.085677581491367e21
            u.attrs["UnitMass_in_g"] = 1e10 * MSUN_G
            u.attrs["UnitVelocity_in_cm_per_s"] = 1e5
            g = f.create_group("PartType1")
            g["Coordinates"] = rng.normal(size=(5, 3)).astype(np.float32)
            g["Velocities"] = rng.normal(size=(5, 3)).astype(np.float32)
            g["ParticleIDs"] = np.arange(5, dtype=np.uint32)
        out = os.path.join(self.dir, "gadget2.gadget4.hdf5")
        rc, stdout, err = self.convert(other, "--to", "gadget", "--out", out)
        self.assertEqual(rc, 0, err)
        self.assertIn("no Softening dataset", stdout)  # the reader's note is passed on
        a, b = snapshot_values(other), snapshot_values(out)
        for key in ("id", "type", "pos", "vel"):
            np.testing.assert_array_equal(a[key], b[key], key)
        np.testing.assert_allclose(b["mass"], 1e6, rtol=1e-15)
        self.assertEqual(b["time"], 0.25)

    def test_csv(self):
        out = os.path.join(self.dir, "ic.csv")
        rc, _, err = self.convert(self.ic, "--to", "csv", "--out", out)
        self.assertEqual(rc, 0, err)
        with open(out) as f:
            header = f.readline().strip().split(",")
        self.assertEqual(header, ["id", "type", "x_kpc", "y_kpc", "z_kpc", "vx_kms", "vy_kms", "vz_kms",
                                  "mass_msun", "softening_kpc"])
        t = np.loadtxt(out, delimiter=",", skiprows=1)
        a = snapshot_values(self.ic)
        np.testing.assert_array_equal(t[:, 0].astype(np.uint64), a["id"])
        np.testing.assert_array_equal(t[:, 1], a["type"])
        np.testing.assert_array_equal(t[:, 2:5], a["pos"])
        np.testing.assert_array_equal(t[:, 5:8], a["vel"])
        np.testing.assert_allclose(t[:, 8], a["mass"], rtol=2.3e-16, atol=0)
        np.testing.assert_array_equal(t[:, 9], a["eps"])

    def test_nemo_ascii(self):
        out = os.path.join(self.dir, "ic.atos")
        rc, stdout, err = self.convert(self.ic, "--to", "nemo")
        self.assertEqual(rc, 0, err)
        self.assertIn("atos in=", stdout)
        with open(out) as f:
            tokens = f.read().split()
        a = snapshot_values(self.ic)
        n = len(a["id"])
        self.assertEqual(int(tokens[0]), n)
        self.assertEqual(int(tokens[1]), 3)
        self.assertEqual(float(tokens[2]), a["time"])
        values = np.array(tokens[3:], dtype=float)
        self.assertEqual(values.size, 7 * n)
        np.testing.assert_allclose(values[:n] / G, a["mass"], rtol=1e-15)
        np.testing.assert_array_equal(values[n:4 * n].reshape(n, 3), a["pos"])
        np.testing.assert_array_equal(values[4 * n:].reshape(n, 3), a["vel"])

    def test_refusals(self):
        out = os.path.join(self.dir, "kept.csv")
        with open(out, "w") as f:
            f.write("keep me\n")
        rc, _, err = self.convert(self.ic, "--to", "csv", "--out", out)
        self.assertNotEqual(rc, 0)
        self.assertIn("--force", err)
        self.assertEqual(len(err.strip().splitlines()), 1)
        with open(out) as f:
            self.assertEqual(f.read(), "keep me\n")
        rc, _, err = self.convert(self.ic, "--to", "fits")
        self.assertNotEqual(rc, 0)
        rc, _, err = self.convert(os.path.join(self.dir, "missing.hdf5"), "--to", "csv")
        self.assertNotEqual(rc, 0)
        self.assertIn("missing.hdf5", err)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
