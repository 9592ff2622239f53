"""gcstream.analyze: the stream analysis of `gcstream analyze` on a snapshot, a run
directory or plain arrays, returning the document `gcstream analyze --json` writes."""
import os

import astropy.units as u
import numpy as np

from . import _gcstream, _json
from ._snapshot import Snapshot, family_code
from ._units import column, rows3, value_in

# The options of `gcstream analyze`, by their AnalyzeOptions names (the CLI's flags:
# --segment-deg is segment_deg, --clip is clip_sigma, --wrap-window wrap_window_sigma,
# --mask-radius mask_radius_kpc, ...).
OPTIONS = ("species", "segment_deg", "segment_kpc", "stars_per_segment", "clip_sigma", "wrap_window_sigma",
           "min_stars_per_segment", "min_stream_stars", "track_degree", "mask_radius_kpc", "observer", "from_gyr",
           "linalg", "device")
_ALIASES = {"clip": "clip_sigma", "wrap_window": "wrap_window_sigma", "mask_radius": "mask_radius_kpc"}
_LENGTHS = {"segment_deg": u.deg, "segment_kpc": u.kpc, "mask_radius_kpc": u.kpc, "from_gyr": u.Gyr}


def _options(kwargs):
    out = {}
    for key, value in kwargs.items():
        key = _ALIASES.get(key, key)
        if key not in OPTIONS:
            raise TypeError(f"analyze() got an unknown option {key!r} (options: {', '.join(OPTIONS)})")
        if value is None:
            continue
        if key in _LENGTHS:
            v = value_in(value, _LENGTHS[key], key)
            value = [float(x) for x in np.atleast_1d(v)] if key.startswith("segment") else float(v)
        out[key] = value
    return out


def _result(text, points):
    doc = _json.loads(text)
    return (doc["report"], doc["points"]) if points else doc["report"]


def analyze(x, v=None, m=None, *, components=None, softenings=None, time=None, host=None, parameters=None,
            label="arrays", points=False, units=None, **options):
    """The stream statistics of `gcstream analyze`, as the dict its --json writes:
    {"input", "observer", "options", "snapshots": [{"w_pc", "sigma_lz", "sigma_vlos",
    ...}], "time_series" (a run directory)}.

    x: a snapshot file or run directory (path), a Snapshot, or positions (N, 3) [kpc or a
    Quantity] with v (N, 3) [km/s] and m (N,) [Msun] of particles from any code. For
    arrays, components names each particle's family ("cluster", the GC's stars, by
    default; "dark_matter", "stellar_halo" or a GADGET type, one for all or one per
    particle), softenings [kpc] (0 by default), time [Gyr], and the host galaxy whose
    tidal field and circular speed the analysis uses: host ("DB98", the default, "none"
    or a GalPot file) or the run's parameters ("Section:key" -> value, as a Snapshot's).

    options: those of `gcstream analyze` (species, segment_deg, segment_kpc,
    stars_per_segment, clip_sigma, wrap_window_sigma, min_stars_per_segment,
    min_stream_stars, track_degree, mask_radius_kpc, observer, from_gyr, linalg,
    device); units: "gadget" or "msun" for a file without unit attributes.
    points=True: also the last snapshot's per-particle stream coordinates (--export).
    """
    opts = _options(options)
    if isinstance(x, (str, os.PathLike)):
        if v is not None or m is not None:
            raise TypeError("analyze(path) takes no velocities or masses")
        if units is not None:
            opts["units"] = units
        opts["input"] = os.fspath(x)
        return _result(_gcstream.analyze_path(_json.dumps(opts)), points)
    if isinstance(x, Snapshot):
        if v is not None or m is not None:
            raise TypeError("analyze(snapshot) takes no velocities or masses")
        return _result(_gcstream.analyze_arrays(x.positions, x.velocities, x.masses, x.softenings,
                                                np.ascontiguousarray(x.components, dtype=np.uint8), x._time,
                                                x._parameter_list, x.path, _json.dumps(opts)), points)
    if v is None or m is None:
        raise TypeError("analyze(x, v, m): give positions, velocities and masses (or a snapshot or a path)")
    pos = rows3(x, u.kpc, "positions")
    n = pos.shape[0]
    vel = rows3(v, u.km / u.s, "velocities")
    mass = column(m, u.Msun, "masses", n)
    soft = column(0.0 if softenings is None else softenings, u.kpc, "softenings", n)
    if components is None:
        comp = np.full(n, 4, dtype=np.uint8)
    elif isinstance(components, (str, int, np.integer)):
        comp = np.full(n, family_code(components), dtype=np.uint8)
    else:
        comp = np.array([family_code(c) for c in np.asarray(components).tolist()], dtype=np.uint8)
    t = 0.0 if time is None else float(value_in(time, u.Gyr, "time")) / _gcstream.time_unit_gyr
    if parameters is not None and host is not None:
        raise TypeError("give host or parameters, not both")
    if parameters is None:
        host = "DB98" if host is None else os.fspath(host)
        parameters = ([("HostGalaxy:model", host)] if host in ("DB98", "none")
                      else [("HostGalaxy:model", "galpot"), ("HostGalaxy:galpot_file", host)])
    elif isinstance(parameters, dict):
        parameters = list(parameters.items())
    parameters = [(str(k), str(val)) for k, val in parameters]
    return _result(_gcstream.analyze_arrays(pos, vel, mass, soft, comp, t, parameters, str(label), _json.dumps(opts)),
                   points)
