"""gcstream.population and gcstream.classify: the records of `gcstream population
--json` and `gcstream classify --json` from a DataFrame, a dict of columns or a file."""
import math
import os
import re
from importlib import resources

import numpy as np

from . import _gcstream, _json


def _cell(x):
    """A table cell as the CSV text the CLI would read: empty for a missing value."""
    if x is None:
        return ""
    if isinstance(x, (float, np.floating)):
        x = float(x)
        return "" if math.isnan(x) else repr(x)
    if isinstance(x, (bool, np.bool_)):
        return "true" if x else "false"
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    try:
        import pandas as pd
        if x is pd.NA or x is pd.NaT:
            return ""
    except ImportError:
        pass
    return str(x)


def _table(table):
    """(header, rows) of a pandas DataFrame or a dict of equal-length columns."""
    try:
        import pandas as pd
    except ImportError:
        pd = None
    if pd is not None and isinstance(table, pd.DataFrame):
        header = [str(c) for c in table.columns]
        rows = [[_cell(v) for v in row] for row in table.itertuples(index=False, name=None)]
        return header, rows
    if isinstance(table, dict):
        header = [str(c) for c in table]
        columns = [list(np.asarray(table[c], dtype=object).ravel()) for c in table]
        n = {len(c) for c in columns}
        if len(n) > 1:
            raise ValueError(f"the columns differ in length ({sorted(n)})")
        return header, [[_cell(c[i]) for c in columns] for i in range(n.pop() if n else 0)]
    raise TypeError(f"expected a path, a pandas DataFrame or a dict of columns, not {type(table).__name__}")


def population(table, *, group_by="model", segment_deg=5, statistics=None, prior="flat", seed_scatter="intrinsic",
               walkers=32, steps=3000, seed=1, samples=2000, grid_cells=200, points=False):
    """The eq. 1 fits of `gcstream population`: one record per group and statistic, as
    its --json writes them (group, statistic, n, mean_median, mean_p16, mean_p84,
    dispersion_median, ..., grid, sampler, samples; a group of fewer than 3 streams
    skipped: True with its reason). table: a results CSV or a suite directory (path), a
    pandas DataFrame or a dict of columns with the same columns (name, the group column,
    w_pc, w_pc_err, ...). points=True: also the streams of each fit (the figure's data)."""
    opts = {"group_by": group_by, "segment_deg": float(segment_deg), "prior": prior, "seed_scatter": seed_scatter,
            "walkers": int(walkers), "steps": int(steps), "seed": int(seed), "samples": int(samples),
            "grid_cells": int(grid_cells)}
    if statistics is not None:
        opts["statistics"] = [statistics] if isinstance(statistics, str) else list(statistics)
    if isinstance(table, (str, os.PathLike)):
        text = _gcstream.population_file(os.fspath(table), _json.dumps(opts))
    else:
        header, rows = _table(table)
        text = _gcstream.population_table(header, rows, "table", _json.dumps(opts))
    doc = _json.loads(text)
    return (doc["records"], doc["points"]) if points else doc["records"]


def default_populations():
    """The populations classify uses by default: $GCSTREAM_POPULATIONS, else the paper's
    (analysis/data/paper_populations.json, installed with the package)."""
    env = os.environ.get("GCSTREAM_POPULATIONS")
    if env:
        return env
    return str(resources.files("gcstream") / "data" / "paper_populations.json")


_MEASUREMENT = re.compile(r"^\s*([^+±]+?)\s*(?:(?:\+-|\+/-|±)\s*(.+?))?\s*$")


def _measurement(name, x):
    """A measurement as [value, error]: a number (exact, error 0), (value, error), or
    "V+-E" (also "V+/-E", "V±E"; "V" alone is exact), as the CLI's --w takes them."""
    has_err = False
    try:
        if isinstance(x, str):
            m = _MEASUREMENT.match(x)
            value, has_err = float(m.group(1)), m.group(2) is not None
            err = float(m.group(2)) if has_err else 0.0
        elif isinstance(x, (tuple, list)) and len(x) == 2:
            value, err, has_err = float(x[0]), float(x[1]), True
        else:
            value, err = float(x), 0.0
    except (AttributeError, TypeError, ValueError):
        raise ValueError(f"{name} {x!r}: expected a number, (value, error) or 'VALUE+-ERROR'") from None
    if not (math.isfinite(value) and math.isfinite(err)):
        raise ValueError(f"{name} {x!r}: expected finite numbers")
    if has_err and err <= 0:
        raise ValueError(f"{name} {x!r}: the uncertainty must be positive")
    return [value, err]


def classify(w=None, sigma_lz=None, sigma_vlos=None, *, name="stream", streams=None, populations=None, prior=None,
             far_p=1e-3):
    """The posterior probability that a stream comes from each population, as `gcstream
    classify --json`'s records (name, p_in_situ, p_cored, p_cuspy, p_SCu, ...,
    log_likelihood, tail_probability, most_probable, far_from_all).

    One stream: w [pc], sigma_lz [kpc km/s], sigma_vlos [km/s], each a number, (value,
    error) or "V+-E" (any subset); or streams: a CSV path, a DataFrame or a dict of
    columns (name and any of w_pc, w_pc_err, sigma_lz, ...). populations: the records
    of gcstream.population, a file of `gcstream population --json`, or None for the
    paper's (default_populations()). prior: weights of the kinds, {"in_situ": 1,
    "cored": 1, "cuspy": 1}."""
    single = {k: val for k, val in (("w_pc", w), ("sigma_lz", sigma_lz), ("sigma_vlos", sigma_vlos)) if val is not None}
    if bool(single) == (streams is not None):
        raise ValueError("give either w/sigma_lz/sigma_vlos for one stream or streams")
    if single:
        doc = {"streams": [{"name": str(name), "values": {k: _measurement(k, val) for k, val in single.items()}}]}
    elif isinstance(streams, (str, os.PathLike)):
        doc = {"file": os.fspath(streams)}
    else:
        header, rows = _table(streams)
        doc = {"table": {"header": header, "rows": rows, "source": "streams"}}
    if populations is None:
        populations = default_populations()
    pops = ({"file": os.fspath(populations)} if isinstance(populations, (str, os.PathLike))
            else {"records": populations, "source": "populations"})
    opts = {"far_p": float(far_p), "prior": dict(prior or {})}
    return _json.loads(_gcstream.classify(_json.dumps(doc), _json.dumps(pops), _json.dumps(opts)))
