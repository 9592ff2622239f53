#!/usr/bin/python3
"""Transverse profiles across the track (stars and DM, in pc) and star counts along phi1 (|Delta phi2| < 1.5 deg).

Usage: plot_profiles.py ANALYSIS_JSON PROFILES_PNG COUNTS_PNG
ANALYSIS_JSON is `gcstream analyze --json FILE` (or RUN_DIR/figures/analysis.json of
`gcstream plot`); the last snapshot's profiles are drawn. The profiles are histograms of
Delta phi2 in degrees; they are drawn in pc across the track at the stream's mean
heliocentric distance (the star-weighted mean of its segments' distances, else the GC
remnant's), over a few times the measured width w.
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

PC_PER_DEG_PER_KPC = 1000.0 * np.pi / 180.0  # pc across the line of sight per degree, per kpc of distance


def stream_distance_kpc(snap):
    """The stream's mean distance: its segments' distances weighted by their stars, else the GC remnant's."""
    for stat in snap.get("statistics") or []:
        segs = [s for s in stat.get("segments", []) if s.get("distance_kpc") and s.get("n")]
        if segs:
            n = np.array([s["n"] for s in segs], float)
            d = np.array([s["distance_kpc"] for s in segs], float)
            return float((n * d).sum() / n.sum()), "stream's mean distance"
    gc = snap.get("gc_remnant")
    if gc and gc.get("distance_kpc"):
        return float(gc["distance_kpc"]), "GC remnant's distance"
    return None, None


def number(x):
    """123, 1470, 0.0812: pc and degrees without exponents."""
    return f"{x:.0f}" if abs(x) >= 100 else f"{x:.3g}"


def rebin(edges, counts, per_bin=10):
    """Merges neighbouring bins (by 1, 2, 4, 5, 10 or 20) until the profile's core, +-2 rms,
    holds at least `per_bin` particles per bin on average: a DM subsample of a few hundred
    particles would otherwise be noise in 0.1-degree bins."""
    centres = 0.5 * (edges[1:] + edges[:-1])
    rms = np.sqrt((counts * centres ** 2).sum() / counts.sum())
    width = np.diff(edges).mean()
    for k in [k for k in (1, 2, 4, 5, 10, 20) if counts.size % k == 0]:
        if counts.sum() * k * width / max(4 * rms, k * width) >= per_bin:
            break
    if k == 1:
        return edges, counts
    return edges[::k], counts.reshape(-1, k).sum(axis=1)


def nonzero_extent(edges, counts, keep=0.998):
    """Half-width about 0 holding the fraction `keep` of the counts."""
    centres = 0.5 * (edges[1:] + edges[:-1])
    order = np.argsort(np.abs(centres))
    cum = np.cumsum(counts[order]) / counts.sum()
    k = min(np.searchsorted(cum, keep), len(order) - 1)
    return np.abs(centres[order[k]]) + 0.5 * np.abs(np.diff(edges)).max()


def profiles_figure(snap, title, out):
    prof = snap["profiles"]
    distance, source = stream_distance_kpc(snap)
    scale = distance * PC_PER_DEG_PER_KPC if distance else 1.0
    unit = "pc" if distance else "deg"
    w = snap.get("w_pc") if distance else None
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    drawn, extents, lowest, highest = [], [], [], []
    for key, colour, label in (("stars", "C0", "GC stars"), ("dm", "0.4", "DM (dwarf-stream proxy)")):
        h = prof[key]
        counts = np.array(h["counts"], float)
        if counts.sum() == 0:
            continue
        edges_deg = np.array(h["edges_deg"], float)
        edges_deg, counts = rebin(edges_deg, counts)
        edges = edges_deg * scale
        density = counts / counts.sum() / np.diff(edges)  # normalised so both shapes compare
        centres = 0.5 * (edges[1:] + edges[:-1])
        rms = np.sqrt((counts * centres ** 2).sum() / counts.sum())
        bin_deg = np.diff(edges_deg).mean()
        bins = f", {bin_deg:.2g}$^\\circ$ = {number(bin_deg * scale)} pc bins" if distance else f", {bin_deg:.2g}$^\\circ$ bins"
        drawn.append((edges, density, colour, f"{label}: {int(counts.sum())}, rms {number(rms)} {unit}{bins}"))
        extents.append(nonzero_extent(edges, counts))
        lowest.append(density[density > 0].min())
        highest.append(density.max())
    if drawn:
        full = np.abs(drawn[0][0]).max()
        half = extents[0] * 1.15  # the stars' profile sets the range; the DM is cut where it is wider
        if w:
            half = max(half, 5 * w)
        half = min(half, full)
        for (edges, density, colour, label), extent in zip(drawn, extents):
            if extent > half * 1.01:
                label += f" (extends to $\\pm${number(extent)} {unit})"
            ax.stairs(density, edges, color=colour, label=label)
        if w:
            x = np.linspace(-half, half, 400)
            ax.plot(x, np.exp(-0.5 * (x / w) ** 2) / (np.sqrt(2 * np.pi) * w), "--", color="C3", lw=1,
                    label=f"Gaussian of the measured w = {number(w)} pc")
            for s in (-1, 1):
                ax.axvline(s * w, color="C3", lw=0.6, ls=":", label=r"$\pm w$" if s > 0 else None)
        ax.set_xlim(-half, half)
        ax.set_yscale("log")
        ax.set_ylim(0.5 * min(lowest), 10 * max(highest))  # the legend above the peak
        ax.legend(fontsize=7, loc="upper right")
    else:
        ax.text(0.5, 0.5, "no stream stars outside the remnant masks", ha="center", transform=ax.transAxes)
    if distance:
        ax.set_xlabel(f"offset across the track [pc]  (at D = {distance:.1f} kpc, the {source})")
    else:
        ax.set_xlabel(r"$\Delta\phi_2$ about the track [deg]")
    ax.set_ylabel(f"normalised density [1/{unit}]")
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(out, dpi=130)


def counts_figure(snap, title, out):
    prof = snap["profiles"]
    fig, ax = plt.subplots(figsize=(9, 3.5))
    h = prof["counts_along_phi1"]
    edges, counts, errors = np.array(h["edges_deg"]), np.array(h["counts"]), np.array(h["errors"])
    bin_deg = np.diff(edges).mean() if edges.size > 1 else None
    if counts.size and counts.sum() > 0:
        centres = 0.5 * (edges[1:] + edges[:-1])
        ax.errorbar(centres, counts, yerr=errors, fmt=".", ms=3, lw=0.8, label="stream stars (Poisson errors)")
        gc = snap.get("gc_remnant")
        if gc:
            ax.axvspan(-1, 1, color="red", alpha=0.15, label="GC remnant (masked)")
        ax.legend(fontsize=8)
    else:
        ax.text(0.5, 0.5, "no stream stars outside the remnant masks", ha="center", transform=ax.transAxes)
    ax.set_xlabel(r"$\phi_1$ [deg]")
    per = f"per {bin_deg:.2g}$^\\circ$ bin" if bin_deg else "per bin"
    ax.set_ylabel(f"stars {per}\n" + r"($|\Delta\phi_2| < 1.5^\circ$)")
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(out, dpi=130)


def main(path, out_profiles, out_counts):
    with open(path) as f:
        snap = json.load(f)["snapshots"][-1]
    title = f"{snap['file'].split('/')[-1]}  t = {snap['time_gyr']:.2f} Gyr"
    profiles_figure(snap, title, out_profiles)
    counts_figure(snap, title, out_counts)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
