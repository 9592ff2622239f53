#!/usr/bin/python3
"""A run's diagnostics.csv versus time: the galactocentric orbit r(t) of the GC (and of the
subhalo), the GC's bound fraction, the energy drift and, when the run has a subhalo, its
masses and the GC - subhalo distance. Panels whose data are all NaN (a run without a
subhalo) are left out.

Usage: plot_diagnostics.py DIAGNOSTICS_CSV OUT_PNG
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from orbit_turning_points import turning_points


def column(d, key):
    return d[key] if key in d.dtype.names else np.full(d.shape, np.nan)


def finite(y):
    return np.isfinite(y).any()


def radius(d, prefix):
    return np.sqrt(column(d, prefix + "_x") ** 2 + column(d, prefix + "_y") ** 2 + column(d, prefix + "_z") ** 2)


def has_subhalo(d):
    """Subhalo columns carry data: a finite mass, or a position that is not the origin throughout."""
    masses = ("subhalo_mass_3kpc", "subhalo_bound_mass", "subhalo_bound_mass_tree")
    if any(finite(column(d, k)) for k in masses) or finite(column(d, "r_com_kpc")):
        return True
    r = radius(d, "subhalo")
    return finite(r) and np.nanmax(r) > 0


def orbit_panel(ax, t, d, subhalo):
    r = radius(d, "gc")
    ax.plot(t, r, color="k", lw=1, label="GC")
    if subhalo:
        rs = radius(d, "subhalo")
        ok = np.isfinite(rs)
        ax.plot(t[ok], rs[ok], color="C1", lw=1, label="subhalo")
    peri, apo = turning_points(r)
    if peri.size:
        ax.plot(t[peri], r[peri], "v", color="C3", ms=5, label=f"GC pericentres ({r[peri].min():.3g}-{r[peri].max():.3g} kpc)")
    if apo.size:
        ax.plot(t[apo], r[apo], "^", color="C2", ms=5, label=f"GC apocentres ({r[apo].min():.3g}-{r[apo].max():.3g} kpc)")
    ax.set_ylim(0, 1.35 * np.nanmax(r))
    ax.set_ylabel("galactocentric r [kpc]")
    ax.legend(fontsize=7, loc="upper center", ncol=2)


def bound_panel(ax, t, d, subhalo):
    ax.plot(t, d["gc_bound_fraction"], label="GC")
    if subhalo and "subhalo_bound_fraction" in d.dtype.names and finite(d["subhalo_bound_fraction"]):
        ax.plot(t, d["subhalo_bound_fraction"], label="subhalo")
        ax.legend(fontsize=7)
    ax.set_ylabel("bound mass fraction\n(dimensionless)")
    ax.set_ylim(0, 1.05)


def energy_panel(ax, t, d, subhalo):
    drift = np.abs(d["energy_drift"])
    ok = np.isfinite(drift) & (drift > 0)
    ax.plot(t[ok], drift[ok])
    ax.set_yscale("log")
    ax.set_ylabel(r"$|\Delta E / E|$ (relative)")


def subhalo_mass_panel(ax, t, d, subhalo):
    for key, label, style in (("subhalo_mass_3kpc", "M(<3 kpc)", "-"),
                              ("subhalo_bound_mass", "self-bound (spherical)", "-"),
                              ("subhalo_bound_mass_tree", "self-bound (N-body potential)", "o")):
        y = column(d, key)
        ok = np.isfinite(y) & (y > 0)
        if ok.any():
            ax.plot(t[ok], y[ok], style, ms=3, label=label)
    ax.set_yscale("log")
    ax.set_ylabel(r"subhalo mass [M$_\odot$]")
    ax.legend(fontsize=7)


def separation_panel(ax, t, d, subhalo):
    y = d["r_com_kpc"]
    ok = np.isfinite(y)
    ax.plot(t[ok], y[ok])
    ax.set_ylabel(r"$r_{COM}$ GC - subhalo [kpc]")


def main(path, out):
    d = np.genfromtxt(path, delimiter=",", names=True)
    d = np.atleast_1d(d)
    t = d["time_gyr"]
    subhalo = has_subhalo(d)
    panels = [orbit_panel, bound_panel]
    if subhalo:
        masses = ("subhalo_mass_3kpc", "subhalo_bound_mass", "subhalo_bound_mass_tree")
        if any(finite(column(d, k)) and np.nanmax(column(d, k)) > 0 for k in masses):
            panels.append(subhalo_mass_panel)
        if finite(column(d, "r_com_kpc")):
            panels.append(separation_panel)
    panels.append(energy_panel)
    cols = 3 if len(panels) == 3 else 2  # three panels (no subhalo) in one row: no empty quarter
    rows = (len(panels) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(5 * cols, 3.2 * rows + 0.4), sharex=True, squeeze=False)
    flat = list(axes.flat)
    for ax, panel in zip(flat, panels):
        panel(ax, t, d, subhalo)
    for ax in flat[len(panels):]:
        ax.remove()
    for col in range(cols):  # the time axis under the lowest panel of each column
        column_axes = [ax for k, ax in enumerate(flat[:len(panels)]) if k % cols == col]
        if column_axes:
            column_axes[-1].set_xlabel("t [Gyr]")
            column_axes[-1].xaxis.set_tick_params(labelbottom=True)
    run = os.path.basename(os.path.dirname(os.path.abspath(path)))
    fig.suptitle(f"diagnostics of {run} ({'with' if subhalo else 'no'} subhalo): {path}", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
