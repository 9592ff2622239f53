#!/usr/bin/python3
"""The README's main-job block against today's output of the main job.

Two steps, two ctests (tests/docs/CMakeLists.txt):
  readme_main_job.py run --gcstream EXE --work DIR     (docs.main_job_run, a fixture)
      runs `build/tools/gcstream run` (the main job) in DIR laid out like the clone's
      root (a build/tools/gcstream link to EXE), as tools/docs-main-job does, and keeps
      its output in DIR/output.txt and the run in DIR/gcstream-demo (docs.readme_commands
      runs the README's quick commands on a copy of it);
  readme_main_job.py check --readme README.md --output DIR/output.txt   (docs.readme_main_job)
      compares the fenced block between <!-- main-job-output:begin --> and
      <!-- main-job-output:end --> with that output.

The check: the same lines in the same form (every line with its numbers masked, and the
device's name, must be equal: a new or reworded line means the block is stale), and
the numbers within tolerances: the stream's and the remnant's star counts within 6%,
w, sigma_Lz, sigma_vlos and the remnant's radii within 10%, their spreads over segments
within 50%, the energy drift within a factor 3; timings (the done line's seconds, the
time: line) are not compared; everything else (particles, steps, snapshots, segment
lengths, the next-steps list) exactly. The stream is chaotic and each device rounds
differently: across code versions and kernel profiles the counts have moved by up to 5%
and the dispersions by ~2% (docs/validation.md#the-main-job-across-versions).

When it fails because the program's output changed on purpose, rewrite the block:
tools/docs-main-job. Both steps exit 77 (skipped) under GCSTREAM_DEVICE or
GCSTREAM_KERNEL_PROFILE, CI's other passes: the block is the default device's output.
Run by the Debian /usr/bin/python3, standard library only.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

SKIP = 77
BEGIN = "<!-- main-job-output:begin -->"
END = "<!-- main-job-output:end -->"
PROGRESS = re.compile(r"^\s*\d+%\s+t = ")  # a progress line (a terminal rewrites it in place)
# A number not glued to a word (phi1, snapshot_012, DB98 stay words).
NUMBER = re.compile(r"(?<![A-Za-z0-9_.])[-+]?\d+(?:\.\d+)?(?:e[-+]?\d+)?(?![A-Za-z0-9_])")
DEVICE = re.compile(r"^(device: )[^;]*(;.*)$")


def skipped() -> bool:
    for var in ("GCSTREAM_DEVICE", "GCSTREAM_KERNEL_PROFILE"):
        if os.environ.get(var):
            print(f"skipped: {var}={os.environ[var]} (the README's block is the default device's output)")
            return True
    return False


def clean(text):
    return [l.rstrip() for l in text.splitlines() if l.strip() and not PROGRESS.match(l)]


def readme_block(readme: Path):
    text = readme.read_text()
    if text.count(BEGIN) != 1 or text.count(END) != 1:
        sys.exit(f"{readme}: needs one {BEGIN} and one {END} (tools/docs-main-job writes between them)")
    inner = text.split(BEGIN, 1)[1].split(END, 1)[0]
    m = re.search(r"^```text\n(.*?)^```", inner, re.S | re.M)
    if not m:
        sys.exit(f"{readme}: no ```text block between the main-job markers: run tools/docs-main-job")
    return clean(m.group(1))


# Tolerances per line, by the line's start: one entry per number of the line, in order.
# ("rel", x): |a - b| <= x |b|; ("abs", x); ("factor", f): same sign, ratio within f;
# "skip": a timing; "exact": equal as numbers. Lines not listed: every number exact.
COUNT, STAT, SPREAD = ("rel", 0.06), ("rel", 0.10), ("rel", 0.50)
RULES = [
    ("done:", ["exact", "exact", "exact", "skip", ("factor", 3.0), "exact"]),
    ("time:", None),  # every number a timing
    ("snapshot_", ["exact", "exact", COUNT, ("abs", 3.0)]),
    ("GC remnant:", [COUNT, COUNT, STAT, ("rel", 0.05), "exact"]),
    ("host orbit:", [("rel", 1e-4), ("rel", 1e-4), "exact"]),
]
SEGMENT_ROW = re.compile(r"^\s*\d+ deg\s")  # "  5 deg   4   119.4 +- 8.3   13.49 +- 3.99 ..."
SEGMENT_RULE = ["exact", ("abs", 1), STAT, SPREAD, STAT, SPREAD, STAT, SPREAD, STAT]


def rule_for(line):
    s = line.strip()
    if SEGMENT_ROW.match(line):
        return SEGMENT_RULE
    for prefix, rule in RULES:
        if s.startswith(prefix):
            return rule if rule is not None else "skip-all"
    return None


def form(line):
    line = DEVICE.sub(r"\1<device>\2", line)
    return NUMBER.sub("#", line)


def numbers(line):
    return [float(x) for x in NUMBER.findall(DEVICE.sub(r"\1<device>\2", line))]


def within(kind, got, want):
    if kind == "skip":
        return True
    if kind == "exact":
        return got == want
    k, x = kind
    if k == "rel":
        return abs(got - want) <= x * abs(want) + 1e-12
    if k == "abs":
        return abs(got - want) <= x
    if k == "factor":
        return want != 0 and got * want > 0 and 1 / x <= got / want <= x
    raise ValueError(kind)


def describe(kind):
    if kind == "exact":
        return "exactly"
    k, x = kind
    return {"rel": f"within {x:.0%}", "abs": f"within {x:g}", "factor": f"within a factor {x:g}"}[k]


def check(readme: Path, output: Path) -> int:
    want = readme_block(readme)
    got = clean(output.read_text())
    problems = []
    if [form(l) for l in want] != [form(l) for l in got]:
        import difflib
        diff = "\n".join(difflib.unified_diff([form(l) for l in want], [form(l) for l in got],
                                              "README block (numbers as #)", "today's output", lineterm=""))
        problems.append("the output's lines differ in form from the README's block:\n" + diff)
    else:
        for w, g in zip(want, got):
            rule = rule_for(w)
            if rule == "skip-all":
                continue
            wn, gn = numbers(w), numbers(g)
            kinds = rule if rule is not None else ["exact"] * len(wn)
            if len(kinds) != len(wn):
                problems.append(f"{len(wn)} numbers where the rule expects {len(kinds)}: {w.strip()}")
                continue
            for i, (kind, a, b) in enumerate(zip(kinds, gn, wn)):
                if not within(kind, a, b):
                    problems.append(f"number {i + 1} of '{w.strip()[:60]}': README {b:g}, today {a:g} "
                                    f"(must agree {describe(kind)})")
    if problems:
        print(f"{readme}'s main-job block does not match today's `gcstream run`:")
        for p in problems:
            print("  " + p)
        print("today's output:\n" + "\n".join(got))
        print("If the program's output changed on purpose, rewrite the block: tools/docs-main-job")
        return 1
    print(f"README's main-job block matches today's output ({len(got)} lines; counts within 6%, "
          "statistics within 10%, timings excepted)")
    return 0


def run(gcstream: Path, work: Path) -> int:
    shutil.rmtree(work, ignore_errors=True)
    (work / "build" / "tools").mkdir(parents=True)
    (work / "build" / "tools" / "gcstream").symlink_to(gcstream.resolve())
    t0 = time.monotonic()
    p = subprocess.run(["build/tools/gcstream", "run"], cwd=work, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
    (work / "output.txt").write_text(p.stdout)
    print(p.stdout)
    print(f"the main job: exit {p.returncode} in {time.monotonic() - t0:.1f} s, output in {work / 'output.txt'}")
    return 0 if p.returncode == 0 else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="step", required=True)
    r = sub.add_parser("run")
    r.add_argument("--gcstream", required=True)
    r.add_argument("--work", required=True)
    c = sub.add_parser("check")
    c.add_argument("--readme", required=True)
    c.add_argument("--output", required=True)
    a = ap.parse_args()
    if skipped():
        return SKIP
    if a.step == "run":
        return run(Path(a.gcstream), Path(a.work))
    return check(Path(a.readme), Path(a.output))


if __name__ == "__main__":
    sys.exit(main())
