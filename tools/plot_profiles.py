#!/usr/bin/python3
"""Transverse Delta phi2 profiles (stars and DM) and star counts along phi1 (|Delta phi2| < 1.5 deg).

Usage: plot_profiles.py ANALYSIS_JSON PROFILES_PNG COUNTS_PNG
ANALYSIS_JSON is `gcstream analyze --json FILE` (or RUN_DIR/figures/analysis.json of
`gcstream plot`); the last snapshot's profiles are drawn.
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main(path, out_profiles, out_counts):
    with open(path) as f:
        snap = json.load(f)["snapshots"][-1]
    prof = snap["profiles"]
    title = f"{snap['file'].split('/')[-1]}  t = {snap['time_gyr']:.2f} Gyr"

    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for key, colour, label in (("stars", "C0", "GC stars"), ("dm", "0.4", "DM (dwarf-stream proxy)")):
        h = prof[key]
        counts = np.array(h["counts"])
        if counts.sum() == 0:
            continue
        edges = np.array(h["edges_deg"])
        density = counts / counts.sum() / np.diff(edges)  # normalised so both shapes compare
        ax.step(edges[:-1], density, where="post", color=colour, label=label)
    ax.set_yscale("log")
    ax.set_xlabel(r"$\Delta\phi_2$ about the track [deg]")
    ax.set_ylabel("normalised density [1/deg]")
    ax.set_title(title)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out_profiles, dpi=130)

    fig, ax = plt.subplots(figsize=(9, 3.5))
    h = prof["counts_along_phi1"]
    edges, counts, errors = np.array(h["edges_deg"]), np.array(h["counts"]), np.array(h["errors"])
    if counts.size:
        centres = 0.5 * (edges[1:] + edges[:-1])
        ax.errorbar(centres, counts, yerr=errors, fmt=".", ms=3, lw=0.8)
    gc = snap.get("gc_remnant")
    if gc:
        ax.axvspan(-1, 1, color="red", alpha=0.15, label="GC remnant (masked)")
        ax.legend(fontsize=8)
    ax.set_xlabel(r"$\phi_1$ [deg]")
    ax.set_ylabel(r"stars per bin, $|\Delta\phi_2| < 1.5^\circ$")
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(out_counts, dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
