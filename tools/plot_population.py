#!/usr/bin/python3
"""The comparison figure: per-run w, sigma_Lz, sigma_vlos with error bars, one row per run
named on the left and grouped by model (upper panels), and the fitted eq. 1 Gaussians of
each group (lower panels), as in the paper's comparison figure.

Usage: plot_population.py POPULATION_PLOT_JSON OUT_PNG [REFERENCE_JSON]
POPULATION_PLOT_JSON is written by `gcstream population RESULTS --plot DIR` (DIR/population_plot.json).
REFERENCE_JSON (e.g. analysis/data/paper_populations.json, the paper's Gaussians) is drawn
dashed beside each group's fit where it has the same group and statistic.
Each axis spans every run's error bar and every group's mean (the paper's too), on a log
scale where the values span more than a factor of 20; on a log axis an error bar that
reaches zero or below is drawn to the axis edge and ends in an arrow.
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.transforms import blended_transform_factory
import numpy as np

LABELS = {"w_pc": "w [pc]", "sigma_lz": r"$\sigma_{L_z}$ [kpc km/s]", "sigma_vlos": r"$\sigma_{v_{los}}$ [km/s]"}
LOG_RATIO = 20  # values spanning more than this factor: log axis


def floats(values):
    return np.array([np.nan if v is None else v for v in values], dtype=float)


def short_labels(names):
    """Run names without the '_'-separated parts every run of the group shares (and those parts)."""
    parts = [n.split("_") for n in names]
    common = set(parts[0]).intersection(*parts[1:]) if len(parts) > 1 else set()
    short = ["_".join(p for p in ps if p not in common) or n for ps, n in zip(parts, names)]
    shared = "_".join(p for p in parts[0] if p in common)
    return short, shared


def axis_range(x, e, means):
    """(lo, hi, log) holding every x +- e and every mean."""
    x, e = x[np.isfinite(x)], np.where(np.isfinite(e), e, 0)[np.isfinite(x)]
    means = means[np.isfinite(means)]
    centres = np.concatenate([x, means])
    if not centres.size:
        return 0.0, 1.0, False
    positive = centres[centres > 0]
    log = positive.size > 1 and positive.min() > 0 and positive.max() / positive.min() > LOG_RATIO and (centres > 0).all()
    lower, upper = np.concatenate([x - e, means]), np.concatenate([x + e, means])
    if log:
        ends = lower[lower > 0]
        lo = min(ends.min(), positive.min() / 3) if ends.size else positive.min() / 3
        lo = max(lo, positive.min() / 30)  # a bar reaching far below (or to <= 0) ends in an arrow at the edge
        hi = upper.max()
        pad = (hi / lo) ** 0.04
        return lo / pad, hi * pad, True
    lo, hi = lower.min(), upper.max()
    if lo > 0 and lo < 0.3 * hi:
        lo = 0.0
    pad = 0.05 * (hi - lo if hi > lo else abs(hi) or 1)
    return (lo - pad if lo != 0 else 0.0), hi + pad, False


def main(path, out, reference=None):
    with open(path) as f:
        doc = json.load(f)
    paper = {}
    if reference:
        with open(reference) as f:
            paper = {(r["group"], r["statistic"]): r for r in json.load(f)["records"]}
    statistics = [s for s in LABELS if any(p["statistic"] == s for p in doc["points"])]
    groups = list(dict.fromkeys(p["group"] for p in doc["points"]))
    colour = {g: f"C{k % 10}" for k, g in enumerate(groups)}
    fits = {(r["group"], r["statistic"]): r for r in doc["records"] if not r.get("skipped")}

    # One row per run, the same in every column: the runs of each group in order, a gap between groups.
    rows, names_of = {}, {}
    for g in groups:
        names = []
        for p in doc["points"]:
            if p["group"] == g:
                for k, n in enumerate(p.get("name") or [f"run {j + 1}" for j in range(len(p["value"]))]):
                    if n not in names:
                        names.append(n)
        names_of[g] = names
    row = 0
    ticks, tick_labels, tick_colours, group_rows = [], [], [], {}
    for g in groups:
        short, shared = short_labels(names_of[g])
        first = row
        for n, s in zip(names_of[g], short):
            rows[(g, n)] = row
            ticks.append(row)
            tick_labels.append(s)
            tick_colours.append(colour[g])
            row += 1
        group_rows[g] = (first, row - 1, shared)
        row += 1
    n_rows = max(row - 1, 1)
    label_size = float(np.clip(260 / n_rows, 4, 8))

    upper_height = max(3.5, 0.17 * n_rows)
    fig, axes = plt.subplots(2, len(statistics), figsize=(4.3 * len(statistics) + 1.2, upper_height + 2.6), squeeze=False,
                             gridspec_kw={"height_ratios": [upper_height, 2.0]}, sharex="col")
    for col, stat in enumerate(statistics):
        upper, lower = axes[0, col], axes[1, col]
        xs, es, means = [], [], []
        for g in groups:
            for p in doc["points"]:
                if p["group"] == g and p["statistic"] == stat:
                    xs.extend(floats(p["value"]))
                    es.extend(floats(p["err"]))
            for source in (fits, paper):
                r = source.get((g, stat))
                if r is not None and r.get("mean_median") is not None:
                    means.append(r["mean_median"])
        lo, hi, log = axis_range(np.array(xs, float), np.array(es, float), np.array(means, float))
        for g in groups:
            for p in doc["points"]:
                if p["group"] != g or p["statistic"] != stat:
                    continue
                x, e = floats(p["value"]), floats(p["err"])
                e = np.where(np.isfinite(e), e, 0)
                names = p.get("name") or [f"run {j + 1}" for j in range(len(x))]
                y = np.array([rows[(g, n)] for n in names], float)
                left = np.minimum(e, x - lo) if log else e  # on a log axis, to the edge at most
                upper.errorbar(x, y, xerr=[left, e], fmt="o", ms=3, lw=1, color=colour[g], capsize=1.5)
                cut = log & (x - e <= lo)
                if cut.any():
                    upper.plot(np.full(cut.sum(), lo), y[cut], "<", ms=4, color=colour[g], clip_on=False)
        if log:
            upper.set_xscale("log")
        upper.set_xlim(lo, hi)
        upper.set_ylim(n_rows - 0.3, -0.7)  # first run on top
        upper.grid(axis="x", lw=0.3, alpha=0.5)
        for g in groups[1:]:
            upper.axhline(group_rows[g][0] - 1, color="0.8", lw=0.6)
        upper.set_yticks(ticks)
        if col == 0:
            upper.set_yticklabels(tick_labels, fontsize=label_size)
            for label, c in zip(upper.get_yticklabels(), tick_colours):
                label.set_color(c)
            upper.set_ylabel(f"runs, by {doc['group_by']}")
        else:
            upper.tick_params(axis="y", labelleft=False)
        if col == len(statistics) - 1:  # the group names on the right
            where = blended_transform_factory(upper.transAxes, upper.transData)
            for g in groups:
                first, last, shared = group_rows[g]
                text = f"{g}\n({last - first + 1} runs)" + (f"\n{shared}" if shared and shared != g else "")
                upper.text(1.03, 0.5 * (first + last), text, transform=where, color=colour[g], fontsize=8,
                           va="center", ha="left", fontweight="bold")

        grid = np.geomspace(lo, hi, 800) if log else np.linspace(lo, hi, 800)
        for g in groups:
            r = fits.get((g, stat))
            if r is None or r.get("mean_median") is None:
                continue
            mu, sd = r["mean_median"], max(r["dispersion_median"], 1e-3 * abs(r["mean_median"]))
            lower.plot(grid, np.exp(-0.5 * ((grid - mu) / sd) ** 2), color=colour[g],
                       label=f"{g}: {mu:.3g} $\\pm$ {r['dispersion_median']:.2g}")
            lower.axvspan(r["mean_p16"], r["mean_p84"], color=colour[g], alpha=0.15, lw=0)
        for g in groups:
            p = paper.get((g, stat))
            if p is None:
                continue
            mu, sd = p["mean_median"], max(p["dispersion_median"], 1e-3 * abs(p["mean_median"]))
            lower.plot(grid, np.exp(-0.5 * ((grid - mu) / sd) ** 2), color=colour[g], ls="--", lw=1,
                       label=f"{g}, paper: {mu:.3g} $\\pm$ {p['dispersion_median']:.2g}")
        lower.set_xlabel(LABELS[stat])
        lower.set_ylim(0, 1.08)
        lower.set_yticks([0, 0.5, 1])
        if col == 0:
            lower.set_ylabel("eq. 1 Gaussian\n(peak = 1)", fontsize=8)
        else:
            lower.tick_params(axis="y", labelleft=False)
        if lower.has_data():
            lower.legend(fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.32), ncol=2, frameon=False)
        else:
            lower.text(0.5, 0.5, "no group fitted (fewer than 3 runs)", ha="center", transform=lower.transAxes, fontsize=8)
    fig.suptitle(f"eq. 1 populations ({doc['segment_deg']:g}-degree segments): runs with 1-sigma errors (top); "
                 "each group's fitted Gaussian, median <x> +- sigma_x, band: 16-84% of <x> (bottom)"
                 + ("; dashed: the paper" if paper else ""), fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=130)


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    main(*sys.argv[1:])
