#!/usr/bin/python3
"""(w, sigma_Lz, sigma_vlos) versus time with the linear fits (% per Gyr), one line per segment length.

Usage: plot_time_series.py ANALYSIS_JSON OUT_PNG
ANALYSIS_JSON is `gcstream analyze RUN_DIR --json FILE` (or `gcstream plot`'s analysis.json).
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def as_array(values):
    return np.array([np.nan if v is None else v for v in values], dtype=float)


def main(path, out):
    with open(path) as f:
        report = json.load(f)
    series = report.get("time_series", [])
    fig, axes = plt.subplots(3, 1, figsize=(6.5, 8), sharex=True)
    keys = (("w_pc", "w [pc]"), ("sigma_lz", r"$\sigma_{L_z}$ [kpc km/s]"), ("sigma_vlos", r"$\sigma_{v_{los}}$ [km/s]"))
    for k, ts in enumerate(series):
        t = as_array(ts["time_gyr"])
        for ax, (key, label) in zip(axes, keys):
            y, e = as_array(ts[key]), as_array(ts[key + "_err"])
            fit = ts["fit"][key]
            legend = ts["segmentation"]
            if fit["slope_per_gyr"] is not None:
                legend += f": {fit['percent_per_gyr']:+.1f} %/Gyr"
                tt = t[(t >= ts["from_gyr"]) & np.isfinite(y)]  # over the fitted snapshots only
                ax.plot(tt, fit["intercept"] + fit["slope_per_gyr"] * tt, color=f"C{k}", lw=1)
            ax.errorbar(t, y, yerr=e, fmt="o", ms=3, color=f"C{k}", label=legend)
            ax.set_ylabel(label)
    for ax in axes:
        if ax.has_data():
            ax.legend(fontsize=7)
    axes[-1].set_xlabel("t [Gyr]")
    if not series:
        axes[0].set_title("single snapshot: no time series")
    fig.tight_layout()
    fig.savefig(out, dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
