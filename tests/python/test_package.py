"""The gcstream Python package (python/, docs/python.md) against the gcstream CLI: the
same numbers from the same C++ libraries, and Python exceptions for bad input.

Usage: PYTHON test_package.py GCSTREAM_EXE   (PYTHON: the venv of tools/setup, with the
package installed: build/python-venv/bin/pip install --no-build-isolation --no-deps ./python)

- read_snapshot: particles by family as numpy arrays (views of the reader's arrays),
  Quantities in kpc, km/s, Msun, the time in Gyr, against h5py; units= as --units;
- analyze on a path, a Snapshot and plain arrays: `gcstream analyze --json`'s document
  on a snapshot of the main job run to 0.5 Gyr, and of the run directory;
- Run: config, status, diagnostics (pandas), snapshots; Config (the C++ schema's checks,
  dict and YAML round trips) and run (the CLI as a child process, polled);
- galactocentric_frame / stream_frame: astropy's and gala's frames give the CLI's phi1, phi2;
- population and classify on a CSV path, a DataFrame and a dict: the CLI's records;
- HostGalaxy: `gcstream potential`'s values; Suite.collect: `suite collect`'s files;
- errors: ValueError/RuntimeError/TypeError with the C++ message, no crash.
"""
import json
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile
import unittest

import astropy.units as u
import h5py
import numpy as np
import pandas as pd

import gcstream

EXE = None
ENV = dict(os.environ, POCL_SIGFPE_HANDLER="0")
SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
# Options under which the 0.5 Gyr snapshot has a stream to measure (600 stars outside a
# 0.1 kpc mask): the CLI's flags and the Python names.
CLI_OPTIONS = ["--mask-radius", "0.1", "--min-stream-stars", "40", "--min-stars-per-segment", "10", "--segment-deg", "10,30"]
PY_OPTIONS = dict(mask_radius_kpc=0.1, min_stream_stars=40, min_stars_per_segment=10, segment_deg=[10, 30])


def cli(*args, json_out=True):
    cmd = [EXE, *map(str, args)] + (["--json", "-"] if json_out else [])
    r = subprocess.run(cmd, env=ENV, capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: {r.stderr.strip()}")
    return json.loads(r.stdout) if json_out else r


def results_table(path, per_model=8, seed=3):
    """A results table of three populations (as tests/e2e/test_population_cli.cpp's)."""
    rng = random.Random(seed)
    truth = [("in_situ", 45, 15, 9, 1, 0.7, 0.2), ("SCo", 260, 25, 35, 3, 2.0, 0.3), ("SCu", 745, 30, 110, 5, 5.5, 0.5)]
    with open(path, "w") as f:
        f.write("name,model,w_pc,w_pc_err,sigma_lz,sigma_lz_err,sigma_vlos,sigma_vlos_err\n")
        for model, *t in truth:
            for i in range(per_model if model != "SCo" else 2):  # SCo: too few, left out
                cells = [f"{model}_{i}", model]
                for m, s in ((t[0], t[1]), (t[2], t[3]), (t[4], t[5])):
                    err = 0.1 * m
                    cells += [repr(m + s * rng.gauss(0, 1) + err * rng.gauss(0, 1)), repr(err)]
                f.write(",".join(cells) + "\n")


class Package(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="gcstream-package-")
        cls.run_dir = os.path.join(cls.tmp, "run")
        cli("run", "-P", "Integration:t_end=0.5", "--no-plot", "--out", cls.run_dir, json_out=False)
        cls.snap = os.path.join(cls.run_dir, "snapshot_002.hdf5")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_read_snapshot(self):
        s = gcstream.read_snapshot(self.snap)
        self.assertEqual(list(s.families), ["cluster"])
        stars = s["cluster"]
        self.assertEqual(len(stars), 5000)
        self.assertEqual(stars.positions.unit, u.kpc)
        self.assertEqual(stars.velocities.unit, u.km / u.s)
        self.assertEqual(stars.masses.unit, u.Msun)
        self.assertEqual(s.positions.shape, (5000, 3))
        self.assertEqual(s.ids.dtype, np.uint64)
        self.assertTrue(np.shares_memory(stars.positions.value, s.positions))  # a view, no copy
        with h5py.File(self.snap, "r") as f:
            g = f["PartType4"]
            np.testing.assert_array_equal(stars.positions.value, g["Coordinates"][()])
            np.testing.assert_array_equal(stars.velocities.value, g["Velocities"][()])
            np.testing.assert_array_equal(stars.ids, g["ParticleIDs"][()])
            np.testing.assert_allclose(stars.masses.value, 10.0, rtol=1e-14)
            self.assertAlmostEqual(s.time.to_value(u.Gyr), float(f["Header"].attrs["Time"]) * 0.977792, places=12)
        self.assertAlmostEqual(s.time.to_value(u.Gyr), 0.5, places=9)
        self.assertEqual(s.parameters["HostGalaxy:model"], "DB98")
        with self.assertRaisesRegex(KeyError, "no 'dark_matter' particles"):
            s["dark_matter"]

        # A file without unit attributes: refused, or read in the declared units.
        bare = os.path.join(self.tmp, "bare.hdf5")
        shutil.copy(self.snap, bare)
        with h5py.File(bare, "r+") as f:
            for key in ("Units",):
                if key in f:
                    del f[key]
            for k in list(f["Parameters"].attrs):
                if k.startswith("Unit"):
                    del f["Parameters"].attrs[k]
            for k in list(f["Header"].attrs):
                if k.startswith("Unit"):
                    del f["Header"].attrs[k]
        with self.assertRaisesRegex(RuntimeError, "--units"):
            gcstream.read_snapshot(bare)
        msun = gcstream.read_snapshot(bare, units="msun")
        gadget = gcstream.read_snapshot(bare, units="gadget")
        np.testing.assert_allclose(gadget.masses, msun.masses * 1e10)
        with self.assertRaisesRegex(ValueError, "units must be"):
            gcstream.read_snapshot(self.snap, units="cgs")
        with self.assertRaisesRegex(RuntimeError, "missing.hdf5"):
            gcstream.read_snapshot(os.path.join(self.tmp, "missing.hdf5"))

    def test_analyze_matches_the_cli(self):
        ref_path = os.path.join(self.tmp, "analyze.json")
        cli("analyze", self.snap, *CLI_OPTIONS, "--json", ref_path, json_out=False)
        with open(ref_path) as f:
            ref = json.load(f)
        snap_ref = ref["snapshots"][0]
        self.assertEqual(snap_ref["status"], "ok")

        self.assertEqual(gcstream.analyze(self.snap, **PY_OPTIONS), ref)  # the whole document
        s = gcstream.read_snapshot(self.snap)
        self.assertEqual(gcstream.analyze(s, **PY_OPTIONS), ref)
        # Plain arrays (as from another code), Quantities in other units, the run's galaxy.
        stars = s["cluster"]
        arrays = gcstream.analyze(stars.positions.to(u.pc), stars.velocities, stars.masses, softenings=stars.softenings,
                                  time=s.time, parameters=s.parameters, **PY_OPTIONS)
        got = arrays["snapshots"][0]
        for key in ("w_pc", "w_pc_err", "sigma_lz", "sigma_lz_err", "sigma_vlos", "sigma_vlos_err", "n_stream"):
            self.assertAlmostEqual(got[key], snap_ref[key], places=9, msg=key)
        self.assertAlmostEqual(got["time_gyr"], snap_ref["time_gyr"], places=12)
        self.assertEqual(arrays["input"], "arrays")
        default_host = gcstream.analyze(stars.positions, stars.velocities, stars.masses, **PY_OPTIONS)
        self.assertAlmostEqual(default_host["snapshots"][0]["w_pc"], snap_ref["w_pc"], places=6)  # DB98 either way

        report, points = gcstream.analyze(self.snap, points=True, **PY_OPTIONS)
        self.assertEqual(len(points["stars"]["phi1"]), 5000)

    def test_frames(self):
        # The observer as astropy's Galactocentric, the stream frame as gala's: the CLI's
        # phi1, phi2 (the export rounds them to 1e-4 deg).
        report, points = gcstream.analyze(self.snap, points=True, **PY_OPTIONS)
        s = gcstream.read_snapshot(self.snap)
        gc = s.galactocentric_frame()

        def v_sun(frame):
            v = frame.galcen_v_sun
            return getattr(v, "d_xyz", getattr(v, "xyz", None)).to_value(u.km / u.s)

        np.testing.assert_allclose(v_sun(gc), report["observer"]["velocity_kms"], rtol=1e-12)
        self.assertEqual(gc.galcen_distance, 8 * u.kpc)
        np.testing.assert_allclose(v_sun(gcstream.galactocentric_frame(report["observer"])), v_sun(gc), rtol=1e-15)
        frame = gcstream.stream_frame(report)
        sc = s.to_skycoord("cluster").transform_to(frame)
        phi1 = (sc.phi1.to_value(u.deg) + 180) % 360 - 180
        np.testing.assert_allclose(phi1, points["stars"]["phi1"], atol=6e-5)
        np.testing.assert_allclose(sc.phi2.to_value(u.deg), points["stars"]["phi2"], atol=6e-5)
        self.assertEqual(len(s.to_skycoord()), len(s))
        with self.assertRaisesRegex(ValueError, "observer must be"):
            gcstream.galactocentric_frame("mars")

    def test_analyze_a_run_directory(self):
        ref = cli("analyze", self.run_dir)
        run = gcstream.Run(self.run_dir)
        self.assertEqual(run.analyze(), ref)
        self.assertEqual(len(ref["time_series"]), 1)

    def test_analyze_refuses_bad_input(self):
        s = gcstream.read_snapshot(self.snap)
        x, v, m = s.positions, s.velocities, s.masses
        for options, message in [(dict(track_degree=20), "track_degree"), (dict(segment_deg=-1), "segment lengths"),
                                 (dict(species="gas"), "species"), (dict(observer="mars"), "observer"),
                                 (dict(linalg="gpu"), "linalg"), (dict(mask_radius_kpc=-1), "mask_radius")]:
            with self.assertRaisesRegex(ValueError, message):
                gcstream.analyze(s, **options)
        with self.assertRaisesRegex(TypeError, "unknown option"):
            gcstream.analyze(s, segments=3)
        with self.assertRaisesRegex(ValueError, "one row per particle"):
            gcstream.analyze(x, v[:10], m)
        bad = x.copy()
        bad[3, 1] = np.nan
        with self.assertRaisesRegex(ValueError, "particle 3: .* finite"):
            gcstream.analyze(bad, v, m)
        with self.assertRaisesRegex(ValueError, "masses must be positive"):
            gcstream.analyze(x, v, -m)
        with self.assertRaisesRegex(ValueError, r"shape \(N, 3\)"):
            gcstream.analyze(x[:, :2], v, m)
        with self.assertRaisesRegex(ValueError, "positions: "):
            gcstream.analyze(x * u.s, v, m)
        with self.assertRaisesRegex(RuntimeError, "no such file or directory"):
            gcstream.analyze(os.path.join(self.tmp, "nothing"))
        with self.assertRaisesRegex(RuntimeError, "no globular-cluster stars"):
            gcstream.analyze(x[:5], v[:5], m[:5], components="dark_matter")

    def test_run(self):
        run = gcstream.Run(self.run_dir)
        self.assertEqual(run.config["Integration"]["t_end"], 0.5)
        self.assertEqual(run.config["HostGalaxy"]["model"], "DB98")
        self.assertEqual(run.status["state"], "done")
        d = run.diagnostics
        self.assertIsInstance(d, pd.DataFrame)
        with open(os.path.join(self.run_dir, "diagnostics.csv")) as f:
            lines = f.read().splitlines()
        self.assertEqual(list(d.columns), lines[0].split(","))
        self.assertEqual(len(d), len(lines) - 1)
        self.assertAlmostEqual(d["time_gyr"].iloc[-1], 0.5)
        self.assertEqual(len(run.table()), len(d))
        self.assertEqual([os.path.basename(p) for p in run.snapshots],
                         ["snapshot_000.hdf5", "snapshot_001.hdf5", "snapshot_002.hdf5"])
        self.assertEqual(run.snapshot().path, self.snap)
        with self.assertRaises(FileNotFoundError):
            gcstream.Run(os.path.join(self.tmp, "nothing"))

    def test_population_and_classify_match_the_cli(self):
        csv = os.path.join(self.tmp, "results.csv")
        results_table(csv)
        ref = cli("population", csv, "--steps", "600", "--samples", "200")
        self.assertEqual(gcstream.population(csv, steps=600, samples=200), ref)
        frame = pd.read_csv(csv)
        self.assertEqual(gcstream.population(frame, steps=600, samples=200), ref)
        self.assertEqual(gcstream.population(frame.to_dict("list"), steps=600, samples=200), ref)
        skipped = [r for r in ref if r["skipped"]]
        self.assertEqual({r["group"] for r in skipped}, {"SCo"})

        pops = os.path.join(self.tmp, "populations.json")
        with open(pops, "w") as f:
            json.dump(ref, f)
        one = ["--w", "60+-10", "--sigma-lz", "12+-3", "--sigma-vlos", "1+-0.3"]
        self.assertEqual(gcstream.classify(w="60+-10", sigma_lz=(12, 3), sigma_vlos="1+-0.3"), cli("classify", *one))
        self.assertEqual(gcstream.classify(w=(700, 70), populations=gcstream.population(csv, steps=600, samples=200),
                                           prior={"in_situ": 2}),
                         cli("classify", "--w", "700+-70", "--populations", pops, "--prior", "in-situ=2"))
        mw = os.path.join(SOURCE, "analysis", "data", "milky_way_streams.csv")
        ref_mw = cli("classify", "--streams", mw)
        self.assertEqual(gcstream.classify(streams=mw), ref_mw)
        self.assertEqual(gcstream.classify(streams=pd.read_csv(mw, comment="#")), ref_mw)

        with self.assertRaisesRegex(RuntimeError, "unknown statistic 'w'"):
            gcstream.population(csv, statistics="w")
        with self.assertRaisesRegex(RuntimeError, "no group column 'family'"):
            gcstream.population(frame, group_by="family")
        with self.assertRaisesRegex(ValueError, "steps must lie"):
            gcstream.population(csv, steps=10)
        with self.assertRaisesRegex(ValueError, "uncertainty must be positive"):
            gcstream.classify(w=(60, -1))
        with self.assertRaisesRegex(ValueError, "expected a number"):
            gcstream.classify(w="wide")
        with self.assertRaisesRegex(ValueError, "either"):
            gcstream.classify()
        with self.assertRaisesRegex(ValueError, "prior 'warm'"):
            gcstream.classify(w=60, prior={"warm": 1})
        with self.assertRaisesRegex(RuntimeError, "populations: record 1 lacks 'statistic'"):
            gcstream.classify(w=60, populations=[{"group": "x"}])

    def test_host_galaxy(self):
        pts = os.path.join(self.tmp, "points.txt")
        with open(pts, "w") as f:
            f.write("8 0\n1 0.5\n30 -4\n")
        ref = cli("potential", "--points", pts)
        host = gcstream.HostGalaxy("DB98")
        xyz = np.array([[p["R"], 0.0, p["z"]] for p in ref])
        phi = host.potential(xyz)
        acc = host.acceleration(xyz * 1000 * u.pc)
        self.assertEqual(phi.unit, (u.km / u.s) ** 2)
        for k, p in enumerate(ref):
            self.assertAlmostEqual(phi[k].value, p["Phi"], delta=1e-9 * abs(p["Phi"]))
            self.assertAlmostEqual(acc[k, 0].value, p["aR"], delta=1e-9 * abs(p["aR"]) + 1e-9)
            self.assertAlmostEqual(acc[k, 2].value, p["az"], delta=1e-9 * abs(p["az"]) + 1e-9)
        self.assertAlmostEqual(host.circular_speed(8 * u.kpc).value, ref[0]["v_c"], places=9)
        self.assertEqual(host.potential([8, 0, 0]).shape, ())
        with self.assertRaisesRegex(ValueError, "point 1 is not finite"):
            host.potential([[8, 0, 0], [np.inf, 0, 0]])
        with self.assertRaisesRegex(ValueError, "no potential"):
            gcstream.HostGalaxy("none")
        with self.assertRaisesRegex(ValueError, "nowhere.Tpot"):
            gcstream.HostGalaxy(os.path.join(self.tmp, "nowhere.Tpot"))

    def test_config_and_run(self):
        from small_run import CONFIG
        import yaml
        c = gcstream.Config(yaml.safe_load(CONFIG))
        self.assertEqual(c["Integration:t_end"], "0.02")
        self.assertEqual(c["Cluster"]["W0"], 2.5)
        self.assertIn("Subhalo:softened_df", c.flat)  # every key, defaults included
        self.assertEqual(gcstream.Config(c.to_yaml()), c)  # YAML round trip
        self.assertEqual(gcstream.Config(c.to_dict()), c)  # dict round trip
        self.assertIn("# ", c.to_yaml(docs=True))
        self.assertEqual(gcstream.Config()["Integration:t_end"], "3")  # the main job
        self.assertEqual(c.replace(Cluster={"W0": 3})["Cluster:W0"], "3")
        with self.assertRaisesRegex(RuntimeError, "Cluster:W0"):
            gcstream.Config({"Cluster": {"W0": 20}})
        with self.assertRaisesRegex(RuntimeError, "Cluster:colour|colour"):
            gcstream.Config({"Cluster": {"colour": "red"}})
        bad = os.path.join(self.tmp, "bad.yaml")
        with open(bad, "w") as f:
            f.write("Cluster:\n  W0: 2.5\n  mass: -1\n")
        with self.assertRaisesRegex(RuntimeError, r"bad\.yaml:3"):
            gcstream.Config.load(bad)

        out = os.path.join(self.tmp, "small")
        run = gcstream.run(c, out=out, progress=True, env={"POCL_SIGFPE_HANDLER": "0"})
        self.assertEqual(run.status["state"], "done")
        self.assertEqual(len(run.snapshots), 3)
        self.assertEqual(gcstream.Config.load(os.path.join(out, "used_parameters.yaml")), c)
        with self.assertRaisesRegex(RuntimeError, "Cluster:W0"):
            gcstream.run({"Cluster": {"W0": 20}}, out=os.path.join(self.tmp, "never"))
        with self.assertRaisesRegex(RuntimeError, "."):
            gcstream.run(c, out=out, progress=False)  # the directory is taken: the CLI's refusal

    def test_suite_collect(self):
        # A planned suite whose runs have not run: each listed with its reason, as the CLI does.
        planned = os.path.join(self.tmp, "suite")
        suite = gcstream.Suite.plan(os.path.join(SOURCE, "examples", "suites", "smoke.yaml"), planned)
        copy = os.path.join(self.tmp, "suite-cli")
        shutil.copytree(planned, copy)
        ref = cli("suite", "collect", copy)
        frame = suite.collect()
        with open(os.path.join(planned, "results.json")) as f:
            self.assertEqual(json.load(f), ref)
        self.assertEqual(len(frame), 8)
        self.assertEqual(set(frame["state"]), {"pending"})
        self.assertEqual(suite.collection["unfinished"], [r["name"] for r in ref])
        with open(os.path.join(copy, "results.csv")) as a, open(os.path.join(planned, "results.csv")) as b:
            self.assertEqual(a.read().replace(copy, planned), b.read())
        self.assertEqual(len(suite.status()), 8)
        with self.assertRaisesRegex(RuntimeError, "not a planned suite"):
            gcstream.Suite(os.path.join(self.tmp, "nothing")).collect()


if __name__ == "__main__":
    EXE = os.path.abspath(sys.argv.pop(1))
    unittest.main(verbosity=2)
