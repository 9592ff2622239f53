"""gcstream.Config (a run config checked by the C++ schema, dict <-> YAML) and
gcstream.run (a run of the CLI as a child process, polled)."""
import os
import signal
import subprocess
import tempfile
import time as _time

from . import _gcstream
from ._run import Run, cli


class Config:
    """A run config, validated by gcstream's own schema (the one `gcstream run` reads):
    every key checked, defaults filled in, errors (RuntimeError) naming the key and, for
    a file, its line.

    Config() is the built-in main job; Config({"Cluster": {"W0": 3}, ...}) or
    Config("YAML text") a config over the defaults; Config.load(path) a file;
    overrides: "Section:key=value" strings applied after it, as `gcstream run -P`."""

    def __init__(self, data=None, overrides=(), name=None):
        import yaml
        if data is None:
            text, name = _gcstream.quick_demo_yaml, name or "<built-in quick demo>"
        elif isinstance(data, dict):
            text, name = yaml.safe_dump(data, sort_keys=False), name or "<dict>"
        elif isinstance(data, str):
            text, name = data, name or "<text>"
        else:
            raise TypeError(f"Config takes a dict, YAML text or None, not {type(data).__name__}")
        self._set(*_gcstream.config_from_yaml(text, name, [str(o) for o in overrides]))

    @classmethod
    def load(cls, path, overrides=()):
        c = cls.__new__(cls)
        c._set(*_gcstream.config_load(os.fspath(path), [str(o) for o in overrides]))
        return c

    def _set(self, text, flat):
        self._yaml = text
        self.flat = dict(flat)  # "Section:key" -> value text

    def to_yaml(self, docs=False):
        """Every value as YAML that `gcstream run` reads back to the same config; docs:
        with a comment per key (unit, allowed values, default or not)."""
        return _gcstream.config_docs(self._yaml, "<config>") if docs else self._yaml

    def to_dict(self):
        """{Section: {key: value}}, every key (values as YAML reads them)."""
        import yaml
        return yaml.safe_load(self._yaml)

    def __getitem__(self, key):
        """config["Cluster:W0"]: the value's text; config["Cluster"]: the section as a dict."""
        if ":" in key:
            return self.flat[key]
        return self.to_dict()[key]

    def replace(self, **sections):
        """A new Config with these values changed: replace(Cluster={"W0": 3})."""
        overrides = [f"{s}:{k}={v}" for s, keys in sections.items() for k, v in keys.items()]
        return Config(self._yaml, overrides, name="<config>")

    def write(self, path):
        with open(path, "w") as f:
            f.write(self._yaml)

    def __eq__(self, other):
        return isinstance(other, Config) and self.flat == other.flat

    def __repr__(self):
        return f"<gcstream.Config {len(self.flat)} values>"


def run(config=None, out=None, *, device=None, overrides=(), progress=True, poll_s=0.5, restart=False, env=None):
    """Runs `gcstream run` on `config` (a Config, a dict or a YAML file's path; None: the
    main job) into `out` as a child process (an in-process run would install its
    SIGINT/SIGTERM handlers in the notebook's kernel) and polls OUT/status.json, with a
    tqdm progress bar when tqdm is installed and progress is true. Returns the Run.
    Interrupting (Ctrl-C, the kernel's stop) sends the run SIGTERM: it writes a
    checkpoint, and run(..., restart=True) continues it. A failed run raises
    RuntimeError with the CLI's error line."""
    if out is None:
        raise TypeError("run() needs out=, the run directory")
    out = os.fspath(out)
    cmd = [cli(), "run"]
    tmp = None
    if restart:
        cmd += ["--restart", out]
    else:
        if isinstance(config, (str, os.PathLike)) and os.path.exists(config):
            cmd.append(os.fspath(config))
        elif config is not None:
            cfg = config if isinstance(config, Config) else Config(config)
            fd, tmp = tempfile.mkstemp(prefix="gcstream-config-", suffix=".yaml")
            with os.fdopen(fd, "w") as f:
                f.write(cfg.to_yaml())
            cmd.append(tmp)
        cmd += ["--out", out, "--no-plot"]
    for o in overrides:
        cmd += ["-P", str(o)]
    if device is not None:
        cmd += ["--device", str(device)]
    bar = None
    if progress:
        try:
            from tqdm.auto import tqdm
            bar = tqdm(total=None, unit="Gyr", desc=os.path.basename(out) or out, bar_format="{l_bar}{bar}| {n:.3f}/{total_fmt} Gyr")
        except ImportError:
            bar = None
    log = tempfile.TemporaryFile(mode="w+")
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=log, env=dict(os.environ, **(env or {})))
    try:
        r = Run.__new__(Run)
        r.path = out
        while proc.poll() is None:
            _time.sleep(poll_s)
            _update(bar, r)
        _update(bar, r)
    except BaseException:
        proc.send_signal(signal.SIGTERM)
        proc.wait()
        raise
    finally:
        if bar is not None:
            bar.close()
        if tmp:
            os.unlink(tmp)
    log.seek(0)
    err = log.read()
    if proc.returncode != 0:
        lines = [l for l in err.splitlines() if l.strip()]
        msg = lines[-1] if lines else f"exit status {proc.returncode}"
        raise RuntimeError(msg.removeprefix("gcstream: error: "))
    return Run(out)


def _update(bar, r):
    if bar is None:
        return
    try:
        s = r.status
    except (OSError, ValueError):
        return
    if not s:
        return
    if s.get("t_end_gyr", -1) > 0 and bar.total != s["t_end_gyr"]:
        bar.total = s["t_end_gyr"]
    if s.get("t_gyr", -1) >= 0:
        bar.n = s["t_gyr"]
        bar.refresh()
