"""The ICRS columns of `gcstream analyze --export` and the frame's "icrs" record
(analysis/icrs.h) against astropy, for both observers.

Usage: PYTHON test_export_icrs.py GCSTREAM_EXE   (PYTHON: the venv of tools/setup, with
the gcstream package installed)

On the initial snapshot of small_run.py's system (500 GC stars about 60 kpc out, written
by `gcstream ic` in a second):
- every star's ra_deg, dec_deg, distance_kpc, pm_ra_cosdec_mas_yr, pm_dec_mas_yr and
  v_los_kms equals astropy's SkyCoord(Galactocentric with
  gcstream.galactocentric_frame(report["observer"])).transform_to(ICRS()) to the export's
  rounding (half of 1e-6 deg, 1e-5 kpc, 1e-4 mas/yr, 1e-3 km/s) plus 1e-8 deg, 1e-8
  relative, 1e-6 mas/yr, 1e-6 km/s; the unrounded conversion is held to those
  tolerances by test_frames_astropy.py;
- the frame's ICRS pole, origin and rotation (not rounded) equal the galactocentric rows
  taken to ICRS with astropy's matrix (1e-9 deg), and gcstream.stream_frame gives the same
  pole and origin from the record as from that conversion.
The largest differences are printed.
"""
import copy
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import astropy.coordinates as coord
import astropy.units as u
import numpy as np
from astropy.coordinates.builtin_frames.galactocentric import get_matrix_vectors

import gcstream
from small_run import write_inputs

EXE = None
ENV = dict(os.environ, POCL_SIGFPE_HANDLER="0")
DEG_TOL = 1e-8
# column: (astropy's value of the ICRS SkyCoord, rounding unit, absolute slack, relative slack)
COLUMNS = {
    "ra_deg": (lambda c: c.ra.to_value(u.deg), 1e-6, DEG_TOL, 0),
    "dec_deg": (lambda c: c.dec.to_value(u.deg), 1e-6, DEG_TOL, 0),
    "distance_kpc": (lambda c: c.distance.to_value(u.kpc), 1e-5, 0, 1e-8),
    "pm_ra_cosdec_mas_yr": (lambda c: c.pm_ra_cosdec.to_value(u.mas / u.yr), 1e-4, 1e-6, 0),
    "pm_dec_mas_yr": (lambda c: c.pm_dec.to_value(u.mas / u.yr), 1e-4, 1e-6, 0),
    "v_los_kms": (lambda c: c.radial_velocity.to_value(u.km / u.s), 1e-3, 1e-6, 0),
}


def separation_deg(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b)), np.dot(a, b)))


class ExportIcrs(unittest.TestCase):
    largest = {}

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="gcstream-export-icrs-")
        write_inputs(EXE, cls.tmp, run=False)
        cls.snap = os.path.join(cls.tmp, "ic.hdf5")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)
        print("\nlargest differences gcstream - astropy:")
        for key, value in sorted(cls.largest.items()):
            print(f"  {key}: {value:.3e}")

    def analyze(self, observer):
        report_path, export_path = (os.path.join(self.tmp, f"{observer}-{name}.json") for name in ("report", "export"))
        cmd = [EXE, "analyze", self.snap, "--observer", observer, "--json", report_path, "--export", export_path]
        r = subprocess.run(cmd, env=ENV, capture_output=True, text=True, timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(report_path) as f, open(export_path) as g:
            return json.load(f), json.load(g)

    def check_observer(self, observer):
        report, export = self.analyze(observer)
        self.assertEqual(report["observer"]["name"], observer)
        gc_frame = gcstream.galactocentric_frame(report["observer"])
        stars = gcstream.read_snapshot(self.snap)["cluster"]
        icrs = coord.SkyCoord(x=stars.positions[:, 0], y=stars.positions[:, 1], z=stars.positions[:, 2],
                              v_x=stars.velocities[:, 0], v_y=stars.velocities[:, 1], v_z=stars.velocities[:, 2],
                              frame=gc_frame).transform_to(coord.ICRS())
        self.assertEqual(len(export["stars"]["phi1"]), len(icrs))
        for key, (value, unit, slack, relative) in COLUMNS.items():
            ref = value(icrs)
            got = np.asarray(export["stars"][key], dtype=float)
            self.assertEqual(got.shape, ref.shape, key)
            diff = np.abs(got - ref)
            if key == "ra_deg":
                diff = np.minimum(diff, 360 - diff)
            self.largest[f"{observer}: {key} (rounded to {unit:g})"] = diff.max()
            beyond = diff - 0.5 * unit * (1 + 1e-9)
            self.assertTrue(np.all(beyond <= slack + relative * np.abs(ref)), f"{observer}: {key}, {beyond.max():.3e}")

        # The frame in ICRS: the galactocentric rows through astropy's matrix.
        frame = report["snapshots"][0]["frame"]
        A, _ = get_matrix_vectors(gc_frame)
        rows = np.asarray(frame["rotation"], dtype=float).reshape(3, 3) @ A
        rows_icrs = np.asarray(frame["icrs"]["rotation"], dtype=float).reshape(3, 3)
        self.largest[f"{observer}: frame rotation rows"] = np.abs(rows_icrs - rows).max()
        np.testing.assert_allclose(rows_icrs, rows, atol=1e-14)
        np.testing.assert_allclose(rows_icrs @ rows_icrs.T, np.eye(3), atol=1e-14)
        for key, k in (("origin", 0), ("pole", 2)):
            record = frame["icrs"][key]
            sky = coord.SkyCoord(coord.CartesianRepresentation(rows[k]), frame="icrs")
            sep = separation_deg(record["xyz"], rows[k])
            self.largest[f"{observer}: frame {key} (deg)"] = sep
            self.assertLess(sep, 1e-9, f"{observer}: frame {key}")
            self.assertAlmostEqual(record["ra_deg"], sky.ra.to_value(u.deg), delta=1e-9)
            self.assertAlmostEqual(record["dec_deg"], sky.dec.to_value(u.deg), delta=1e-9)
            np.testing.assert_array_equal(record["xyz"], rows_icrs[k])

        # stream_frame takes the record; without it (an older report) it converts the
        # galactocentric rows itself: the same frame either way.
        older = copy.deepcopy(report)
        for s in older["snapshots"]:
            del s["frame"]["icrs"]
        from_record, converted = gcstream.stream_frame(report), gcstream.stream_frame(older)
        for key in ("pole", "origin"):
            sep = separation_deg(getattr(from_record, key).cartesian.xyz.value, getattr(converted, key).cartesian.xyz.value)
            self.largest[f"{observer}: stream_frame {key} (deg)"] = sep
            self.assertLess(sep, 1e-9, f"{observer}: stream_frame {key}")

    def test_schoenrich2010(self):
        self.check_observer("schoenrich2010")

    def test_astropy_v4(self):
        self.check_observer("astropy-v4")


if __name__ == "__main__":
    EXE = sys.argv[1]
    unittest.main(argv=sys.argv[:1], verbosity=2)
