"""gcstream.Run (a run directory) and gcstream.Suite (a suite directory)."""
import json
import os
import re
import subprocess
from importlib import resources

from . import _gcstream, _json
from ._snapshot import read_snapshot

_SNAPSHOT = re.compile(r"^snapshot_(\d+)\.hdf5$")


def cli():
    """The gcstream CLI installed with the package ($GCSTREAM_EXE overrides it)."""
    exe = os.environ.get("GCSTREAM_EXE") or str(resources.files("gcstream") / "bin" / "gcstream")
    if not os.access(exe, os.X_OK):
        raise RuntimeError(f"no gcstream CLI at {exe} (reinstall the package, or set GCSTREAM_EXE)")
    return exe


def _cli_json(args):
    """Runs the CLI with --json - and returns its JSON; a failure raises with its message."""
    r = subprocess.run([cli(), *args, "--json", "-"], capture_output=True, text=True)
    if r.returncode != 0:
        lines = [l for l in r.stderr.splitlines() if l.strip()]
        msg = lines[-1] if lines else f"exit status {r.returncode}"
        raise RuntimeError(msg.removeprefix("gcstream: error: "))
    return json.loads(r.stdout)


class Run:
    """A run directory of `gcstream run`: config (its used parameters as a dict),
    status (status.json), diagnostics (diagnostics.csv as a pandas DataFrame; .table()
    as an astropy Table), snapshots (the files, in order), snapshot(k) and analyze()."""

    def __init__(self, path):
        self.path = os.fspath(path)
        if not os.path.isdir(self.path):
            raise FileNotFoundError(f"{self.path}: not a run directory")

    def _file(self, name):
        return os.path.join(self.path, name)

    @property
    def config(self):
        """The run's configuration: used_parameters.yaml (every value the run used), else
        the config.yaml a suite planned; {Section: {key: value}}."""
        import yaml
        for name in ("used_parameters.yaml", "config.yaml"):
            if os.path.exists(self._file(name)):
                with open(self._file(name)) as f:
                    return yaml.safe_load(f) or {}
        raise FileNotFoundError(f"{self.path}: no used_parameters.yaml or config.yaml")

    @property
    def status(self):
        """status.json as a dict (state, t_gyr, t_end_gyr, ...), None before the run wrote one."""
        try:
            with open(self._file("status.json")) as f:
                return json.load(f)
        except FileNotFoundError:
            return None

    @property
    def diagnostics(self):
        import pandas as pd
        path = self._file("diagnostics.csv")
        if not os.path.exists(path):
            raise FileNotFoundError(f"{self.path}: no diagnostics.csv")
        return pd.read_csv(path)

    def table(self):
        """diagnostics.csv as an astropy Table."""
        from astropy.table import Table
        return Table.from_pandas(self.diagnostics)

    @property
    def snapshots(self):
        found = []
        for name in os.listdir(self.path):
            m = _SNAPSHOT.match(name)
            if m:
                found.append((int(m.group(1)), os.path.join(self.path, name)))
        return [p for _, p in sorted(found)]

    def snapshot(self, k=-1, units=None):
        snaps = self.snapshots
        if not snaps:
            raise FileNotFoundError(f"{self.path}: no snapshots")
        return read_snapshot(snaps[k], units=units)

    def analyze(self, **options):
        """`gcstream analyze RUN_DIR`: every snapshot and the time series."""
        from ._analysis import analyze
        return analyze(self.path, **options)

    def __repr__(self):
        s = self.status
        return f"<gcstream.Run {self.path}: {s['state'] if s else 'no status'}, {len(self.snapshots)} snapshots>"


class Suite:
    """A suite directory of `gcstream suite plan`: manifest, status() (`gcstream suite
    status`), collect() (the results table, as `gcstream suite collect` writes it) and
    results (DIR/results.csv as a DataFrame)."""

    def __init__(self, path):
        self.path = os.fspath(path)

    @classmethod
    def plan(cls, suite_file, out):
        """`gcstream suite plan SUITE.yaml --out DIR`."""
        r = subprocess.run([cli(), "suite", "plan", os.fspath(suite_file), "--out", os.fspath(out)],
                           capture_output=True, text=True)
        if r.returncode != 0:
            lines = [l for l in r.stderr.splitlines() if l.strip()]
            raise RuntimeError((lines[-1] if lines else "suite plan failed").removeprefix("gcstream: error: "))
        return cls(out)

    @property
    def manifest(self):
        try:
            with open(os.path.join(self.path, "manifest.json")) as f:
                return json.load(f)
        except FileNotFoundError:
            raise FileNotFoundError(f"{self.path}: not a planned suite (no manifest.json)") from None

    def run(self, name):
        for r in self.manifest["runs"]:
            if r["name"] == name:
                d = r["directory"]
                return Run(d if os.path.isabs(d) else os.path.join(self.path, d))
        raise KeyError(f"{self.path}: no run {name!r}")

    def status(self):
        """The records of `gcstream suite status DIR --json -`, one per run."""
        return _cli_json(["suite", "status", self.path])

    def collect(self, segment_deg=(5.0,)):
        """Writes DIR/results.csv, results.json and seed_scatter.json as `gcstream suite
        collect` does and returns the results as a DataFrame (one row per run, the
        results.csv columns)."""
        seg = [float(segment_deg)] if isinstance(segment_deg, (int, float)) else [float(s) for s in segment_deg]
        self.collection = _json.loads(_gcstream.collect_suite(self.path, seg))
        return self.results

    @property
    def results(self):
        import pandas as pd
        path = os.path.join(self.path, "results.csv")
        if not os.path.exists(path):
            raise FileNotFoundError(f"{self.path}: no results.csv (collect() first)")
        return pd.read_csv(path)
