#!/usr/bin/python3
"""The published populations (docs/results/NAME/population_5deg.json, written by
tools/paper-comparison publish) are what `gcstream population` gives again on the
published results.csv with the same seed: record for record, every number exactly.

Usage: check_published_fits.py GCSTREAM RESULTS_DIR
"""
import json
import subprocess
import sys
from pathlib import Path


def main(exe, results):
    fits = sorted(Path(results).glob("*/population_5deg.json"))
    if not fits:
        sys.exit(f"no published population_5deg.json under {results}")
    for path in fits:
        table = path.parent / "results.csv"
        r = subprocess.run([exe, "population", str(table), "--seed", "1", "--samples", "500", "--json", "-"],
                           capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"{table}: gcstream population failed: {r.stderr.strip()}")
        got, want = json.loads(r.stdout), json.loads(path.read_text())
        if got != want:
            keys = [(w.get("group"), w.get("statistic")) for g, w in zip(got, want) if g != w]
            sys.exit(f"{path}: the fit on {table} differs now (records {keys or 'count'})")
        groups = sorted({(w["group"], w["statistic"]) for w in want if not w.get("skipped")})
        print(f"{path}: reproduced exactly ({len(want)} records; fitted: {groups})")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
