"""Snapshot metadata that other tools read: Parameters/G in the file's own units, yt's
ParticlePlot with the README's bounding_box recipe, and files without unit attributes.

Usage: PYTHON test_snapshot_units_yt.py GCSTREAM_EXE   (PYTHON: the venv of tools/setup)

Writes a 20 Myr run of the small system of small_run.py, then checks, for the IC file
and the last snapshot, read with h5py:
- Parameters/G is G in the file's units: G m / r of the stored values (the masses in
  1e10 Msun) is the potential that the masses in Msun (from UnitMass_in_g) give with
  G = 4.300917e-6 kpc (km/s)^2 / Msun, and G in cgs is astropy's G;
- yt.load(path, bounding_box=[[-L, L]] * 3) (README, "Snapshots") sees every particle,
  and yt.ParticlePlot then draws and saves (a plain yt.load fails there: BoxSize 0);
- a copy of the snapshot without its unit attributes is refused by `gcstream analyze`
  and `gcstream convert` with one line naming the file and --units; with
  `--units gadget` both read it as the original (same analysis, same masses), and
  `--units msun` for a file whose own units say 1e10 Msun is refused.
"""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import astropy.constants
import h5py
import numpy as np
import yt

from small_run import write_inputs

yt.set_log_level(40)

G_MSUN = 4.300917e-6  # kpc (km/s)^2 / Msun, gcstream's G
MSUN_G = 1.988409870698051e33
KPC_CM = 3.085677581491367e21
KMS_CM = 1e5
TYPES = (1, 3, 4)
README = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "README.md")
RECIPE = "bounding_box=[[-L, L]] * 3"  # as README.md writes it


def enclosing_half_width(path):
    """L of the README's recipe: a round number of kpc that encloses every particle."""
    with h5py.File(path, "r") as f:
        r = max(float(np.abs(f[f"PartType{t}/Coordinates"][()]).max()) for t in TYPES)
    return float(math.ceil(1.1 * r))


class SnapshotUnits(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="gcstream-units-")
        cls.dir = cls.tmp.name
        cls.exe = sys.argv[1]
        write_inputs(cls.exe, cls.dir)
        cls.ic = os.path.join(cls.dir, "ic.hdf5")
        cls.snapshot = os.path.join(cls.dir, "run", "snapshot_002.hdf5")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def gcstream(self, *args):
        env = dict(os.environ, POCL_SIGFPE_HANDLER="0")
        r = subprocess.run([self.exe, *args], capture_output=True, text=True, timeout=300, env=env)
        return r.returncode, r.stdout, r.stderr

    def without_units(self, name):
        """A copy of the last snapshot with no unit attributes anywhere (a GADGET-2 file)."""
        path = os.path.join(self.dir, name)
        shutil.copy(self.snapshot, path)
        with h5py.File(path, "r+") as f:
            del f["Units"]
            for key in ("UnitLength_in_cm", "UnitMass_in_g", "UnitVelocity_in_cm_per_s"):
                del f["Parameters"].attrs[key]
        return path

    def test_G_in_the_files_own_units(self):
        for path in (self.ic, self.snapshot):
            with self.subTest(file=os.path.basename(path)), h5py.File(path, "r") as f:
                G = float(f["Parameters"].attrs["G"])
                for group in ("Units", "Parameters"):
                    a = f[group].attrs
                    unit_l, unit_m = float(a["UnitLength_in_cm"]), float(a["UnitMass_in_g"])
                    unit_v = float(a["UnitVelocity_in_cm_per_s"])
                    self.assertAlmostEqual(unit_m / MSUN_G, 1e10, delta=1e-5)
                    # G in cgs with the file's units is Newton's G.
                    G_cgs = G * unit_l * unit_v**2 / unit_m
                    self.assertLess(abs(G_cgs / astropy.constants.G.cgs.value - 1), 1e-5)
                    # G m / r, stored values, in U_V^2; against Msun, kpc and G in Msun terms.
                    m = f["PartType4/Masses"][()]
                    x = f["PartType4/Coordinates"][()]
                    r = np.linalg.norm(x[1:] - x[0], axis=1)
                    phi_stored = G * m[0] / r * (unit_v / KMS_CM) ** 2  # (km/s)^2
                    phi_msun = G_MSUN * (m[0] * unit_m / MSUN_G) / (r * unit_l / KPC_CM)
                    np.testing.assert_allclose(phi_stored, phi_msun, rtol=1e-14)
                self.assertAlmostEqual(G / 43009.17, 1.0, delta=1e-14)

    def test_yt_particle_plot_with_bounding_box(self):
        with open(README) as f:
            self.assertIn(RECIPE, f.read(), "the README's recipe is the one tested here")
        for path in (self.ic, self.snapshot):
            with self.subTest(file=os.path.basename(path)):
                L = enclosing_half_width(path)
                ds = yt.load(path, bounding_box=[[-L, L]] * 3)
                np.testing.assert_array_equal(ds.domain_left_edge.in_units("kpc").d, [-L, -L, -L])
                ad = ds.all_data()
                with h5py.File(path, "r") as f:
                    for t in TYPES:
                        n = f[f"PartType{t}/ParticleIDs"].shape[0]
                        self.assertEqual(ad[f"PartType{t}", "particle_mass"].size, n)
                p = yt.ParticlePlot(ds, ("PartType4", "particle_position_x"), ("PartType4", "particle_position_y"),
                                    ("PartType4", "particle_mass"))
                png = os.path.join(self.dir, os.path.basename(path) + ".png")
                self.assertEqual(p.save(png), [png])
                with open(png, "rb") as f:
                    self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
                self.assertGreater(os.path.getsize(png), 1000)

    def test_file_without_units_refused_then_read_with_units_gadget(self):
        bare = self.without_units("no_units.hdf5")
        rc, out, err = self.gcstream("analyze", bare)
        self.assertNotEqual(rc, 0, out)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        self.assertIn(bare, err)
        self.assertIn("--units", err)
        self.assertIn("no unit attributes", err)

        reports = {}
        for name, args in (("own", [self.snapshot]), ("declared", [bare, "--units", "gadget"])):
            out_json = os.path.join(self.dir, f"analysis_{name}.json")
            rc, out, err = self.gcstream("analyze", *args, "--json", out_json)
            self.assertEqual(rc, 0, err)
            with open(out_json) as f:
                reports[name] = json.load(f)
        own, declared = (reports[k]["snapshots"][0] for k in ("own", "declared"))
        for record in (own, declared):
            record.pop("file", None)
            record.pop("notes", None)
        self.assertEqual(own, declared)
        self.assertAlmostEqual(declared["time_gyr"], 0.02, delta=1e-12)

        # convert: refused, then the masses of the original.
        rc, _, err = self.gcstream("convert", bare, "--to", "csv", "--out", os.path.join(self.dir, "refused.csv"))
        self.assertNotEqual(rc, 0)
        self.assertIn("--units", err)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "refused.csv")))
        fixed = os.path.join(self.dir, "fixed.hdf5")
        rc, out, err = self.gcstream("convert", bare, "--to", "gadget", "--units", "gadget", "--out", fixed)
        self.assertEqual(rc, 0, err)
        self.assertIn("--units gadget", out)  # the reader's note is passed on
        with h5py.File(self.snapshot, "r") as a, h5py.File(fixed, "r") as b:
            for t in TYPES:
                np.testing.assert_array_equal(a[f"PartType{t}/Masses"][()], b[f"PartType{t}/Masses"][()])
                np.testing.assert_array_equal(a[f"PartType{t}/Coordinates"][()], b[f"PartType{t}/Coordinates"][()])
            self.assertEqual(a["Header"].attrs["Time"], b["Header"].attrs["Time"])
            self.assertEqual(a["Units"].attrs["UnitMass_in_g"], b["Units"].attrs["UnitMass_in_g"])

    def test_units_that_disagree_with_the_file_are_refused(self):
        rc, out, err = self.gcstream("analyze", self.snapshot, "--units", "msun")
        self.assertNotEqual(rc, 0, out)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        self.assertIn(self.snapshot, err)
        self.assertIn("disagree with --units msun", err)
        rc, _, err = self.gcstream("analyze", self.snapshot, "--units", "kg")
        self.assertNotEqual(rc, 0)
        self.assertIn("--units", err)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
