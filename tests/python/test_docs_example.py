"""The worked example of docs/python.md, run as written on a fresh run of the main job.

Usage: PYTHON test_docs_example.py GCSTREAM_EXE   (PYTHON: the venv of tools/setup, with
the gcstream package installed)

The example's ```python blocks run in order in a folder holding `gcstream-demo` (made by
`gcstream run --no-plot --out gcstream-demo`, the main job); it must draw its figure,
and the w, sigma_Lz and sigma_vlos it prints must be those of `gcstream analyze --json`
on the same snapshot. GCSTREAM_DOCS_FIGURE=PATH keeps a copy of the figure.
"""
import contextlib
import io
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

DOC = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "docs", "python.md")
ENV = dict(os.environ, POCL_SIGFPE_HANDLER="0")


class DocsExample(unittest.TestCase):
    def test_worked_example(self):
        with open(DOC) as f:
            blocks = re.findall(r"```python\n(.*?)```", f.read(), re.S)
        self.assertTrue(blocks, "docs/python.md has no python example")
        tmp = tempfile.mkdtemp(prefix="gcstream-docs-")
        cwd = os.getcwd()
        try:
            r = subprocess.run([EXE, "run", "--no-plot", "--out", os.path.join(tmp, "gcstream-demo")], env=ENV,
                               capture_output=True, text=True, timeout=600)
            self.assertEqual(r.returncode, 0, r.stderr)
            os.chdir(tmp)
            out = io.StringIO()
            namespace = {"__name__": "__docs__"}
            with contextlib.redirect_stdout(out):
                for block in blocks:
                    exec(compile(block, DOC, "exec"), namespace)
            printed = out.getvalue()
            sys.stdout.write(printed)
            self.assertTrue(os.path.getsize(os.path.join(tmp, "stream_vs_gala.png")) > 10000)
            if os.environ.get("GCSTREAM_DOCS_FIGURE"):
                shutil.copy(os.path.join(tmp, "stream_vs_gala.png"), os.environ["GCSTREAM_DOCS_FIGURE"])

            snap = namespace["snap"].path
            ref = json.loads(subprocess.run([EXE, "analyze", snap, "--json", "-"], env=ENV, capture_output=True,
                                            text=True, timeout=600, check=True).stdout)["snapshots"][0]
            self.assertEqual(ref["status"], "ok")
            self.assertEqual(namespace["s"], ref)
            line = (f"w = {ref['w_pc']:.1f} +- {ref['w_pc_err']:.1f} pc, sigma_Lz = {ref['sigma_lz']:.2f} kpc km/s, "
                    f"sigma_vlos = {ref['sigma_vlos']:.3f} km/s")
            self.assertIn(line, printed)
            self.assertIn("most probable:", printed)
            self.assertGreater(len(namespace["mock"].x), 1000)
        finally:
            os.chdir(cwd)
            shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    EXE = os.path.abspath(sys.argv.pop(1))
    unittest.main(verbosity=2)
