#!/usr/bin/python3
"""Every command of the README runs as written (the ctest docs.readme_commands).

The convention: each fenced `sh` block of README.md is a block of commands, run from the
clone's root after tools/setup, and the line just before its opening fence is one
marker:

    <!-- quick -->   runs in seconds: this test runs the block as written
    <!-- long -->    minutes to hours: this test runs `--help` of every gcstream
                     subcommand the block uses and finds each option it passes in that
                     help; scripts under tools/ must exist and be executable; files it
                     names under examples/, analysis/, tools/ or docs/ must exist
    <!-- setup -->   the two commands (tools/setup && ...): not run here; .ci/run runs
                     the second on a clean clone and docs.readme_main_job the main job
    <!-- slurm -->   needs a Slurm cluster: not run here (the Slurm tests of
                     test_suite_e2e run submit, status and collect against
                     tools/slurm-test-cluster); its gcstream options are checked as for
                     long blocks

A `sh` block without a marker, an unknown marker, or a fence without a language is an
error, as is a README without the two set-up commands. Quick blocks run in order, each
with `bash -e`, in one scratch folder laid out like a fresh clone after tools/setup:
build/tools/gcstream (a link to the program under test), examples/, analysis/, tools/
and docs/ (links to the source tree's), and gcstream-demo/ (a copy of the main job's
run from the fixture docs.main_job_run, since the README's first command makes it).
Quick blocks are fine to write into the folder (suite plans, figures); it is removed at
the end unless --keep.

Usage: readme_commands.py --readme README.md --gcstream EXE --main-job DIR [--keep]
Exits 77 (skipped) under GCSTREAM_DEVICE or GCSTREAM_KERNEL_PROFILE (CI's other passes).
Run by the Debian /usr/bin/python3, standard library only.
"""
import argparse
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SKIP = 77
MARKERS = ("quick", "long", "setup", "slurm")
SETUP_COMMANDS = ("tools/setup && build/tools/gcstream run",
                  "tools/setup && ctest --test-dir build --output-on-failure")
SOURCE_DIRS = ("examples", "analysis", "tools", "docs")
QUICK_TIMEOUT_S = 300


def blocks(readme: Path):
    """[(marker, first line number, text)] of the README's sh blocks; errors on the rest."""
    lines = readme.read_text().splitlines()
    out, errors, i = [], [], 0
    while i < len(lines):
        m = re.match(r"^(\s*)```(\S*)\s*$", lines[i])
        if not m:
            i += 1
            continue
        lang, start = m.group(2), i
        j = i + 1
        while j < len(lines) and not re.match(r"^\s*```\s*$", lines[j]):
            j += 1
        body = "\n".join(lines[start + 1:j])
        prev = lines[start - 1].strip() if start > 0 else ""
        marker = re.fullmatch(r"<!--\s*(\w+)\s*-->", prev)
        if not lang:
            errors.append(f"README.md:{start + 1}: a fence without a language (sh for commands, text for output)")
        elif lang == "sh":
            if not marker:
                errors.append(f"README.md:{start + 1}: a sh block without a marker on the line before it "
                              f"(<!-- {' --> | <!-- '.join(MARKERS)} -->)")
            elif marker.group(1) not in MARKERS:
                errors.append(f"README.md:{start}: unknown marker '{marker.group(1)}' (one of {', '.join(MARKERS)})")
            else:
                out.append((marker.group(1), start + 1, body))
        elif lang in ("bash", "shell", "console", "sh-session"):
            errors.append(f"README.md:{start + 1}: commands go in ```sh blocks with a marker, not ```{lang}")
        i = j + 1
    return out, errors


def commands(body: str):
    """The block's commands: continuation lines joined, comments and blank lines dropped."""
    joined = body.replace("\\\n", " ")
    cmds = []
    for line in joined.splitlines():
        words = shlex.split(line, comments=True)
        if words:
            cmds.append(words)
    return cmds


def subcommand_tree(exe: str, path=()):
    """{name: subtree} of the program's subcommands, from the 'Subcommands:' of --help."""
    text = subprocess.run([exe, *path, "--help"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True).stdout
    tree = {}
    if "Subcommands:" in text:
        for line in text.split("Subcommands:", 1)[1].splitlines():
            m = re.match(r"^  (\S+)\s{2,}", line)
            if m:
                tree[m.group(1)] = None
    for name in tree:
        tree[name] = subcommand_tree(exe, (*path, name))
    return tree


def check_long(words, exe: str, tree, root: Path, where: str):
    """--help of the gcstream subcommand, each option found in it; tools and files exist."""
    errors = []
    if words[0] in ("export", "cd"):
        return errors
    for w in words[1:]:
        first = w.split("/", 1)[0]
        if "/" in w and first in SOURCE_DIRS and not w.startswith("-") and not (root / w).exists():
            errors.append(f"{where}: {w} does not exist in the source tree")
    if words[0].startswith("tools/"):
        if not os.access(root / words[0], os.X_OK):
            errors.append(f"{where}: {words[0]} is not an executable script of the source tree")
        return errors
    if words[0] not in ("build/tools/gcstream", "gcstream"):
        return errors  # not ours (squeue, ...)
    path, node, k = [], tree, 1
    while k < len(words) and node and words[k] in node:
        path.append(words[k])
        node = node[words[k]]
        k += 1
    if not path:
        errors.append(f"{where}: no gcstream subcommand in: {' '.join(words)}")
        return errors
    p = subprocess.run([exe, *path, "--help"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        errors.append(f"{where}: gcstream {' '.join(path)} --help exited {p.returncode}: {p.stdout.strip()[:200]}")
        return errors
    for w in words[k:]:
        if w.startswith("-") and not re.fullmatch(r"-?\d.*", w):
            opt = w.split("=", 1)[0]
            if not re.search(r"(^|[\s,])" + re.escape(opt) + r"(?![\w-])", p.stdout):
                errors.append(f"{where}: gcstream {' '.join(path)} has no option {opt} (its --help)")
    print(f"  ok: gcstream {' '.join(path)} --help, options {' '.join(w for w in words[k:] if w.startswith('-')) or '(none)'}")
    return errors


def scratch_clone(work: Path, exe: Path, root: Path, main_job: Path):
    (work / "build" / "tools").mkdir(parents=True)
    (work / "build" / "tools" / "gcstream").symlink_to(exe.resolve())
    for d in SOURCE_DIRS:
        (work / d).symlink_to(root / d)
    shutil.copytree(main_job, work / "gcstream-demo", symlinks=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--readme", required=True)
    ap.add_argument("--gcstream", required=True)
    ap.add_argument("--main-job", required=True, help="the main job's run directory (gcstream-demo)")
    ap.add_argument("--keep", action="store_true")
    a = ap.parse_args()
    for var in ("GCSTREAM_DEVICE", "GCSTREAM_KERNEL_PROFILE"):
        if os.environ.get(var):
            print(f"skipped: {var}={os.environ[var]} (the README's commands are checked in the default pass)")
            return SKIP

    readme = Path(a.readme).resolve()
    root = readme.parent
    exe = str(Path(a.gcstream).resolve())
    found, errors = blocks(readme)
    setup_text = "\n".join(b for m, _, b in found if m == "setup")
    for c in SETUP_COMMANDS:
        if c not in setup_text:
            errors.append(f"README.md: the set-up command '{c}' is not in a <!-- setup --> block")
    main_job = Path(a.main_job)
    if not (main_job / "snapshot_012.hdf5").exists():
        errors.append(f"{main_job}: no main-job run (the fixture docs.main_job_run makes it)")
    if errors:
        print("\n".join(errors))
        return 1

    tree = subcommand_tree(exe)
    counts = {m: 0 for m in MARKERS}
    work = Path(tempfile.mkdtemp(prefix="gcstream-readme-"))
    try:
        scratch_clone(work, Path(exe), root, main_job)
        for marker, line, body in found:
            counts[marker] += 1
            where = f"README.md:{line}"
            if marker == "setup":
                print(f"{where}: set-up block, not run here (.ci/run; docs.readme_main_job)")
            elif marker in ("long", "slurm"):
                print(f"{where}: {marker} block, --help and options of each command")
                for words in commands(body):
                    errors += check_long(words, exe, tree, root, where)
            else:
                print(f"{where}: quick block, run as written in {work}")
                t0 = time.monotonic()
                try:
                    p = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", body], cwd=work,
                                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                       timeout=QUICK_TIMEOUT_S)
                    rc, out = p.returncode, p.stdout
                except subprocess.TimeoutExpired as e:
                    rc, out = "timeout", (e.stdout or b"").decode(errors="replace") if isinstance(e.stdout, bytes) else (e.stdout or "")
                took = time.monotonic() - t0
                tail = "\n".join(out.splitlines()[-15:])
                if rc != 0:
                    errors.append(f"{where}: the quick block failed ({rc}) after {took:.1f} s:\n{body}\n--- its output's end:\n{tail}")
                else:
                    print(f"  ok in {took:.1f} s")
                    if took > 60:
                        errors.append(f"{where}: a quick block took {took:.0f} s: mark it <!-- long -->")
    finally:
        if a.keep:
            print(f"kept {work}")
        else:
            shutil.rmtree(work, ignore_errors=True)
    print("blocks: " + ", ".join(f"{counts[m]} {m}" for m in MARKERS))
    if errors:
        print("\n".join(errors))
        return 1
    print("every README command checked")
    return 0


if __name__ == "__main__":
    sys.exit(main())
