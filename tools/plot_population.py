#!/usr/bin/python3
"""The comparison figure: per-run w, sigma_Lz, sigma_vlos with error bars grouped by model
(upper panels) and the fitted eq. 1 Gaussians of each group (lower panels), as in the
paper's comparison figure.

Usage: plot_population.py POPULATION_PLOT_JSON OUT_PNG [REFERENCE_JSON]
POPULATION_PLOT_JSON is written by `gcstream population RESULTS --plot DIR` (DIR/population_plot.json).
REFERENCE_JSON (e.g. analysis/data/paper_populations.json, the paper's Gaussians) is drawn
dashed beside each group's fit where it has the same group and statistic.
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

LABELS = {"w_pc": "w [pc]", "sigma_lz": r"$\sigma_{L_z}$ [kpc km/s]", "sigma_vlos": r"$\sigma_{v_{los}}$ [km/s]"}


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
    fits = {(r["group"], r["statistic"]): r for r in doc["records"]}
    fig, axes = plt.subplots(2, len(statistics), figsize=(4.2 * len(statistics), 6.5), squeeze=False,
                             gridspec_kw={"height_ratios": [3, 1]}, sharex="col")
    for col, stat in enumerate(statistics):
        upper, lower = axes[0, col], axes[1, col]
        row, ticks = 0, []
        values = []
        for g in groups:
            pts = [p for p in doc["points"] if p["group"] == g and p["statistic"] == stat]
            if not pts:
                continue
            x, e = np.array(pts[0]["value"], float), np.array(pts[0]["err"], float)
            y = row + np.arange(len(x))
            upper.errorbar(x, y, xerr=e, fmt="o", ms=3, color=colour[g], label=g)
            ticks.append((row + (len(x) - 1) / 2, g))
            row += len(x) + 1
            values.extend(x)  # the range follows the values; error bars may reach past it
        for g in groups:  # the paper's Gaussians inside the range too
            p = paper.get((g, stat))
            if p is not None:
                values.extend([max(p["mean_median"] - 2 * p["dispersion_median"], 1e-3 * p["mean_median"]),
                               p["mean_median"] + 2 * p["dispersion_median"]])
        values = np.array(values)
        positive = values[values > 0]
        log = positive.size and positive.max() / positive.min() > 20
        lo, hi = (positive.min() / 2, positive.max() * 2) if log else (min(0, values.min()), values.max() * 1.25)
        grid = np.geomspace(lo, hi, 600) if log else np.linspace(lo, hi, 600)
        for g in groups:
            r = fits.get((g, stat))
            if r is None:
                continue
            mu, sd = r["mean_median"], max(r["dispersion_median"], 1e-3 * abs(r["mean_median"]))
            gauss = np.exp(-0.5 * ((grid - mu) / sd) ** 2)
            lower.plot(grid, gauss, color=colour[g],
                       label=f"{g}: {mu:.3g} $\\pm$ {r['dispersion_median']:.2g}")
            lower.axvspan(r["mean_p16"], r["mean_p84"], color=colour[g], alpha=0.15, lw=0)
        for g in groups:
            p = paper.get((g, stat))
            if p is None:
                continue
            mu, sd = p["mean_median"], max(p["dispersion_median"], 1e-3 * abs(p["mean_median"]))
            lower.plot(grid, np.exp(-0.5 * ((grid - mu) / sd) ** 2), color=colour[g], ls="--", lw=1,
                       label=f"{g}, paper: {mu:.3g} $\\pm$ {p['dispersion_median']:.2g}")
        if log:
            upper.set_xscale("log")
        upper.set_xlim(lo, hi)
        upper.set_yticks([t for t, _ in ticks])
        upper.set_yticklabels([g for _, g in ticks])
        upper.set_ylabel(f"runs by {doc['group_by']}")
        lower.set_xlabel(LABELS[stat])
        lower.set_yticks([])
        lower.legend(fontsize=6, loc="upper right")
    fig.suptitle(f"eq. 1 populations ({doc['segment_deg']:g}-degree segments): median <x> +- sigma_x", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=130)


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    main(*sys.argv[1:])
