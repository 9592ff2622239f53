#!/usr/bin/python3
"""The stream in phi1-phi2, coloured by L_z, with the GC remnant and micro-galaxy marked.

Usage: plot_stream.py STREAM_JSON OUT_PNG
STREAM_JSON is what `gcstream analyze --export FILE` (or `gcstream plot`) writes: the
last snapshot's stars (phi1, phi2 in the stream frame, L_z, masked flag) and a DM subsample.
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main(path, out):
    with open(path) as f:
        d = json.load(f)
    s = d["stars"]
    phi1, phi2, lz = np.array(s["phi1"]), np.array(s["phi2"]), np.array(s["lz"])
    masked = np.array(s["masked"], dtype=bool)
    fig, ax = plt.subplots(figsize=(10, 4.5))
    if d["dm"]["phi1"]:
        ax.scatter(d["dm"]["phi1"], d["dm"]["phi2"], s=0.3, c="0.8", lw=0, label="DM (subsample)", zorder=0)
    stream = ~masked
    if stream.any():
        lo, hi = np.percentile(lz[stream], [2, 98])
        sc = ax.scatter(phi1[stream], phi2[stream], s=1.5, c=lz[stream], cmap="viridis", vmin=lo, vmax=hi, lw=0,
                        label=f"stream stars ({int(stream.sum())})")
        fig.colorbar(sc, ax=ax, label=r"$L_z$ [kpc km/s]")
    if masked.any():
        ax.scatter(phi1[masked], phi2[masked], s=1, c="0.4", lw=0, label="masked (remnants)")
    for key, marker, label in (("gc_remnant", "*", "GC remnant"), ("micro_galaxy", "D", "micro-galaxy")):
        c = d.get(key)
        if c:
            ax.scatter([c["phi1_deg"]], [c["phi2_deg"]], marker=marker, s=160, facecolor="none", edgecolor="red",
                       lw=1.5, label=f"{label} ({c['bound_mass_msun']:.2g} Msun)", zorder=5)
    if stream.any():
        span = np.percentile(phi2[stream], [0.5, 99.5])
        pad = max(0.5, 0.3 * (span[1] - span[0]))
        ax.set_ylim(span[0] - pad, span[1] + pad)
    else:
        ax.text(0.5, 0.9, "no stream stars outside the remnant masks", ha="center", transform=ax.transAxes)
    ax.set_xlabel(r"$\phi_1$ [deg]")
    ax.set_ylabel(r"$\phi_2$ [deg]")
    ax.set_title(f"{d['file']}  t = {d['time_gyr']:.2f} Gyr" + ("" if d["status"] == "ok" else "  (too few stream stars)"))
    if ax.get_legend_handles_labels()[0]:
        legend = ax.legend(loc="upper right", fontsize=8)
        for h in getattr(legend, "legend_handles", None) or legend.legendHandles:
            if hasattr(h, "get_sizes") and len(h.get_sizes()) and h.get_sizes()[0] < 10:
                h.set_sizes([12])  # the tiny star dots visible in the legend
    fig.tight_layout()
    fig.savefig(out, dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
