#!/usr/bin/python3
"""(w, sigma_Lz, sigma_vlos) versus time, one colour per segment length, below the GC's
galactocentric orbit r(t) with its pericentres and apocentres marked on every panel.

Usage: plot_time_series.py ANALYSIS_JSON OUT_PNG
ANALYSIS_JSON is `gcstream analyze RUN_DIR --json FILE` (or `gcstream plot`'s analysis.json).
The orbit comes from the run's diagnostics.csv (gc_x, gc_y, gc_z; found in the JSON's
input directory, next to the figures folder, or next to the snapshots), else from the GC
remnant's centre in each snapshot (too coarse for pericentres). The statistics swing with
orbital phase, so no straight trend is drawn through all snapshots: the trend (unweighted
least squares, % per Gyr of the mean, as `gcstream analyze` fits it) is fitted over whole
radial orbits only, apocentre to apocentre or pericentre to pericentre, whichever window
holds the most snapshots, and the legend says which.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from orbit_turning_points import turning_points

KEYS = (("w_pc", "w [pc]"), ("sigma_lz", r"$\sigma_{L_z}$ [kpc km/s]"), ("sigma_vlos", r"$\sigma_{v_{los}}$ [km/s]"))
MIN_POINTS = 4  # snapshots a whole-orbit trend needs


def as_array(values):
    return np.array([np.nan if v is None else v for v in values], dtype=float)


def find_diagnostics(path, report):
    candidates = []
    if report.get("input"):
        candidates.append(os.path.join(report["input"], "diagnostics.csv"))
    candidates.append(os.path.join(os.path.dirname(os.path.abspath(path)), os.pardir, "diagnostics.csv"))
    for snap in report.get("snapshots", [])[:1]:
        candidates.append(os.path.join(os.path.dirname(snap["file"]), "diagnostics.csv"))
    return next((c for c in candidates if os.path.isfile(c)), None)


def gc_orbit(path, report):
    """(t, r, source): the GC's galactocentric distance in kpc versus time in Gyr."""
    csv = find_diagnostics(path, report)
    if csv:
        d = np.genfromtxt(csv, delimiter=",", names=True)
        if d.size > 2 and all(k in d.dtype.names for k in ("time_gyr", "gc_x", "gc_y", "gc_z")):
            return np.atleast_1d(d["time_gyr"]), np.sqrt(d["gc_x"] ** 2 + d["gc_y"] ** 2 + d["gc_z"] ** 2), "diagnostics.csv"
    t, r = [], []
    for snap in report.get("snapshots", []):
        gc = snap.get("gc_remnant")
        if gc and gc.get("centre_kpc"):
            t.append(snap["time_gyr"])
            r.append(float(np.linalg.norm(gc["centre_kpc"])))
    return np.array(t), np.array(r), "snapshots"


def whole_orbit_window(t, ok, peri_t, apo_t):
    """The window between two pericentres or two apocentres holding the most usable snapshots."""
    best = None
    for name, anchors in (("apocentre", apo_t), ("pericentre", peri_t)):
        for i in range(len(anchors)):
            for j in range(i + 1, len(anchors)):
                a, b = anchors[i], anchors[j]
                n = int((ok & (t >= a - 1e-9) & (t <= b + 1e-9)).sum())
                key = (n, j - i)
                if n >= MIN_POINTS and (best is None or key > best[0]):
                    best = (key, a, b, j - i, name)
    return None if best is None else best[1:]


def fit_line(t, y):
    slope, intercept = np.polyfit(t, y, 1)
    err = np.nan
    if t.size > 2:
        resid = y - (intercept + slope * t)
        err = np.sqrt((resid ** 2).sum() / (t.size - 2) / ((t - t.mean()) ** 2).sum())
    return slope, intercept, err


def main(path, out):
    with open(path) as f:
        report = json.load(f)
    series = report.get("time_series", [])
    ot, r, source = gc_orbit(path, report)
    peri, apo = turning_points(r) if source == "diagnostics.csv" else (np.array([], int), np.array([], int))
    peri_t, apo_t = ot[peri], ot[apo]

    has_statistics = any(np.isfinite(as_array(ts[key])).any() for ts in series for key, _ in KEYS)
    if has_statistics:
        fig, axes = plt.subplots(4, 1, figsize=(7, 9.5), sharex=True, gridspec_kw={"height_ratios": [1.2, 2, 2, 2]})
    else:  # a single snapshot, or none with a stream: the orbit only
        fig, ax = plt.subplots(figsize=(7, 3))
        axes = [ax]
    ax = axes[0]
    if r.size:
        ax.plot(ot, r, color="k", lw=1, marker="" if source == "diagnostics.csv" else "o", ms=3,
                label="GC" + ("" if source == "diagnostics.csv" else " (at the snapshots only: no diagnostics.csv)"))
        if peri.size:
            ax.plot(peri_t, r[peri], "v", color="C3", ms=6,
                    label=f"pericentres (r = {r[peri].min():.3g}-{r[peri].max():.3g} kpc)")
        if apo.size:
            ax.plot(apo_t, r[apo], "^", color="C2", ms=6,
                    label=f"apocentres (r = {r[apo].min():.3g}-{r[apo].max():.3g} kpc)")
        snaps = np.array([s["time_gyr"] for s in report.get("snapshots", [])], float)
        if snaps.size and source == "diagnostics.csv":
            ax.plot(snaps, np.interp(snaps, ot, r), "o", mfc="none", mec="0.3", ms=4, label="snapshots")
        ax.legend(fontsize=6.5, loc="upper center", ncol=4, handletextpad=0.3, columnspacing=1.0)
        ax.set_ylim(0, 1.45 * np.nanmax(r))  # room for the legend above the orbit
    else:
        ax.text(0.5, 0.5, "no orbit: no diagnostics.csv and no GC remnant", ha="center", transform=ax.transAxes)
    ax.set_ylabel("GC galactocentric\nr [kpc]")

    for ax in axes:
        for tp in peri_t:
            ax.axvline(tp, color="C3", lw=0.7, alpha=0.5)
        for ta in apo_t:
            ax.axvline(ta, color="C2", lw=0.7, ls="--", alpha=0.5)

    used = series if has_statistics else []
    span = (np.nanmax(ot) - np.nanmin(ot)) if ot.size else 1.0
    # The trend of each segmentation and statistic over whole orbits, where there are enough snapshots.
    fits = {}
    for k, ts in enumerate(used):
        t = as_array(ts["time_gyr"])
        for key, _ in KEYS:
            y = as_array(ts[key])
            ok = np.isfinite(y) & (t >= ts.get("from_gyr", 0) - 1e-9)
            window = whole_orbit_window(t, ok, peri_t, apo_t)
            if window:
                a, b = window[0], window[1]
                inside = ok & (t >= a - 1e-9) & (t <= b + 1e-9)
                fits[(k, key)] = (window,) + fit_line(t[inside], y[inside]) + (y[inside].mean(),)
            else:
                fits[(k, key)] = (None, ok.sum())
    windows = {f[0] for f in fits.values() if f[0] is not None}

    def describe(window):
        a, b, orbits, anchor = window
        return f"over {orbits} whole orbit{'s' if orbits > 1 else ''} ({anchor} to {anchor}, {a:.2f}-{b:.2f} Gyr)"

    for k, ts in enumerate(used):
        t = as_array(ts["time_gyr"])
        dodge = 0.008 * span * (k - (len(used) - 1) / 2)  # the segment lengths side by side
        for ax, (key, _) in zip(axes[1:], KEYS):
            y, e = as_array(ts[key]), as_array(ts[key + "_err"])
            legend = ts["segmentation"]
            fit = fits[(k, key)]
            if fit[0] is not None:
                window, slope, intercept, err, mean = fit
                legend += f": {100 * slope / mean:+.1f} $\\pm$ {100 * err / mean:.1f} %/Gyr"
                if len(windows) > 1:
                    legend += " " + describe(window)
                tt = np.array(window[:2])
                ax.plot(tt, intercept + slope * tt, color=f"C{k}", lw=1)
            elif fit[1] >= 2:
                legend += f": no trend (fewer than {MIN_POINTS} snapshots within whole orbits)"
            if np.isfinite(y).any():
                ax.errorbar(t + dodge, y, yerr=np.where(np.isfinite(e), e, 0), fmt="o", ms=3, color=f"C{k}", label=legend)
    if len(axes) > 1 and windows:
        axes[1].set_title("straight trends (% per Gyr of the mean, unweighted) fitted "
                          + (describe(next(iter(windows))) if len(windows) == 1 else "over whole orbits") + " only",
                          fontsize=8)
    for ax, (key, label) in zip(axes[1:], KEYS):
        ax.set_ylabel(label)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=6.5, loc="best")
        else:
            ax.text(0.5, 0.5, "no snapshot with this statistic", ha="center", transform=ax.transAxes)
    axes[-1].set_xlabel("t [Gyr]")
    title = "stream statistics and the GC orbit (pericentres solid red, apocentres dashed green)"
    if not has_statistics:
        title = ("single snapshot: no time series" if len(report.get("snapshots", [])) < 2
                 else "no snapshot has stream statistics (too few stream stars): the GC orbit only")
    axes[0].set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
