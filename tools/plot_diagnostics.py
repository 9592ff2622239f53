#!/usr/bin/python3
"""A run's diagnostics.csv: bound masses, r_COM, f_GC and the energy drift versus time.

Usage: plot_diagnostics.py DIAGNOSTICS_CSV OUT_PNG
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main(path, out):
    d = np.genfromtxt(path, delimiter=",", names=True)
    t = d["time_gyr"]
    fig, axes = plt.subplots(2, 2, figsize=(10, 6.5), sharex=True)
    ax = axes[0, 0]
    for key, label, style in (("subhalo_mass_3kpc", "M(<3 kpc)", "-"),
                              ("subhalo_bound_mass", "self-bound (spherical)", "-"),
                              ("subhalo_bound_mass_tree", "self-bound (N-body potential)", "o")):
        if key in d.dtype.names and np.isfinite(d[key]).any():
            ok = np.isfinite(d[key])
            ax.plot(t[ok], d[key][ok], style, ms=3, label=label)
    ax.set_yscale("log")
    ax.set_ylabel(r"subhalo mass [M$_\odot$]")
    if ax.has_data():
        ax.legend(fontsize=8)
    else:
        ax.text(0.5, 0.5, "no subhalo", ha="center", transform=ax.transAxes)
    axes[0, 1].plot(t, d["gc_bound_fraction"])
    axes[0, 1].set_ylabel(r"$f_{GC}$ (bound fraction)")
    axes[0, 1].set_ylim(0, 1.05)
    ax = axes[1, 0]
    if np.isfinite(d["r_com_kpc"]).any():
        ax.plot(t, d["r_com_kpc"])
    else:
        ax.text(0.5, 0.5, "no subhalo", ha="center", transform=ax.transAxes)
    ax.set_ylabel(r"$r_{COM}$ GC - subhalo [kpc]")
    axes[1, 1].plot(t, np.abs(d["energy_drift"]))
    axes[1, 1].set_yscale("log")
    axes[1, 1].set_ylabel(r"$|\Delta E / E|$")
    for ax in axes[1]:
        ax.set_xlabel("t [Gyr]")
    fig.suptitle(path)
    fig.tight_layout()
    fig.savefig(out, dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
