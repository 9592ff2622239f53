"""gcstream snapshots as pynbody and yt read them with a plain load().

Usage: PYTHON test_snapshots_pynbody_yt.py GCSTREAM_EXE   (PYTHON: the venv of tools/setup)

Writes an IC file (`gcstream ic`) and a 20 Myr run (`gcstream run`) of a small
subhalo + stellar halo + GC system, then checks for the IC file, the first and the
last snapshot: particle counts per family, total mass per component in Msun, mean
position, the time in Gyr, no cosmology (h = 1), no "Assuming default value" warnings
from pynbody, and pynbody's per-particle softening against the file's values. The
reference values are read from the file with h5py (and the masses also against the
config's totals).
"""
import os
import sys
import tempfile
import unittest
import warnings

import h5py
import numpy as np
import pynbody
import yt

from small_run import write_inputs

yt.set_log_level(40)  # errors only: yt's INFO lines say nothing the checks need

T_END_GYR = 0.02
GC_MASS = 5e4  # Cluster:mass, sampled exactly (stars of equal mass)
MSUN_G = 1.988409870698051e33  # the mass unit gcstream's files are written in (IAU nominal)
KPC_CM = 3.085677581491367e21
TYPES = (1, 3, 4)  # dark matter, the dwarf's stars, GC stars
PYNBODY_FAMILY = {1: "dm", 3: "dm", 4: "star"}  # pynbody's default type map (PartType1-3 are dm)


def file_values(path):
    """What the file says, in Msun, kpc, Gyr, read with h5py."""
    out = {}
    with h5py.File(path, "r") as f:
        unit_mass = float(f["Units"].attrs["UnitMass_in_g"]) / MSUN_G
        unit_length = float(f["Units"].attrs["UnitLength_in_cm"]) / KPC_CM
        out["time_gyr"] = float(f["Parameters"].attrs["Time_GYR"])
        for t in TYPES:
            g = f[f"PartType{t}"]
            out[t] = {
                "n": g["ParticleIDs"].shape[0],
                "mass": g["Masses"][()] * unit_mass,
                "pos": g["Coordinates"][()] * unit_length,
                "eps": g["Softening"][()] * unit_length,
            }
    return out


class Snapshots(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="gcstream-pytest-")
        d = cls.tmp.name
        write_inputs(sys.argv[1], d)
        cls.files = {
            "ic": (os.path.join(d, "ic.hdf5"), 0.0),
            "first": (os.path.join(d, "run", "snapshot_000.hdf5"), 0.0),
            "last": (os.path.join(d, "run", "snapshot_002.hdf5"), T_END_GYR),
        }

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def each_file(self):
        for name, (path, t_gyr) in self.files.items():
            with self.subTest(file=name):
                yield path, t_gyr, file_values(path)

    def test_pynbody(self):
        for path, t_gyr, ref in self.each_file():
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                s = pynbody.load(path)
                families = {str(f): s[f] for f in s.families()}
                masses = {k: v["mass"].in_units("g") for k, v in families.items()}
                eps = {k: v["eps"].in_units("kpc") for k, v in families.items()}
                pos = s["pos"].in_units("kpc")
                time_gyr = s.properties["time"].in_units("Gyr")
            messages = [str(w.message) for w in caught]
            self.assertFalse([m for m in messages if "Assuming default value" in m], messages)
            # Nor any other (units inferred from the datasets' attributes, not guessed).
            self.assertEqual(messages, [])
            self.assertEqual(sorted(families), ["dm", "star"])
            for fam in families:
                types = [t for t in TYPES if PYNBODY_FAMILY[t] == fam]
                self.assertEqual(len(families[fam]), sum(ref[t]["n"] for t in types))
                file_mass = np.concatenate([ref[t]["mass"] for t in types])
                # In grams, pynbody's and the file's agree to rounding; in Msun they differ
                # by pynbody's solar mass (1.98847e33 g against the IAU nominal value).
                np.testing.assert_allclose(masses[fam], file_mass * MSUN_G, rtol=1e-12)
                file_eps = np.concatenate([ref[t]["eps"] for t in types])
                np.testing.assert_allclose(eps[fam], file_eps, rtol=1e-12)
            all_pos = np.concatenate([ref[t]["pos"] for t in TYPES])
            np.testing.assert_allclose(pos.mean(axis=0), all_pos.mean(axis=0), rtol=1e-9)
            self.assertAlmostEqual(float(time_gyr), t_gyr, delta=1e-12)
            self.assertAlmostEqual(float(ref["time_gyr"]), t_gyr, delta=1e-12)
            self.assertEqual(float(s.properties["h"]), 1.0)
            self.assertEqual(float(s.properties["omegaM0"]), 0.0)
            self.assertEqual(float(s.properties["omegaL0"]), 0.0)
            self.assertEqual(float(s.properties["a"]), 1.0)

    def test_yt(self):
        for path, t_gyr, ref in self.each_file():
            ds = yt.load(path)
            self.assertEqual(type(ds).__name__, "GadgetHDF5Dataset")
            self.assertFalse(ds.cosmological_simulation)
            self.assertEqual(float(ds.hubble_constant), 1.0)
            ad = ds.all_data()
            for t in TYPES:
                pt = f"PartType{t}"
                m = ad[pt, "Masses"].in_units("Msun").d
                self.assertEqual(m.size, ref[t]["n"])
                self.assertLess(abs(m.sum() / ref[t]["mass"].sum() - 1), 1e-6, pt)
                mean = ad[pt, "Coordinates"].in_units("kpc").d.mean(axis=0)
                np.testing.assert_allclose(mean, ref[t]["pos"].mean(axis=0), rtol=1e-9)
            self.assertLess(abs(ad["PartType4", "Masses"].in_units("Msun").d.sum() / GC_MASS - 1), 1e-6)
            # yt's kpc/(km/s) is 0.97779222 Gyr; the file's Time_GYR uses 0.977792.
            self.assertAlmostEqual(float(ds.current_time.in_units("Gyr")), t_gyr, delta=1e-6 * max(t_gyr, 1e-3))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
