#!/usr/bin/python3
"""Checks that a gcstream snapshot has the GADGET-4 HDF5 layout h5py/pynbody/yt expect.

Usage: /usr/bin/python3 check_snapshot_layout.py SNAPSHOT.h5
Exit 0 when the layout is there; otherwise exit 1 with one message per problem
(exit 2 when h5py/numpy cannot be imported: tools/setup installs python3-h5py).
"""
import sys

try:
    import h5py
    import numpy as np
except ImportError as e:  # Debian's /usr/bin/python3 has them via python3-h5py
    print(f"check_snapshot_layout: cannot import h5py/numpy ({e}); install python3-h5py (tools/setup)")
    sys.exit(2)

NTYPES = 6
HEADER = {  # name: (shape, numpy kind) with kind i = signed, u = unsigned, f = float
    "NumPart_ThisFile": ((NTYPES,), "i"),
    "NumPart_Total": ((NTYPES,), "u"),
    "NumPart_Total_HighWord": ((NTYPES,), "u"),
    "MassTable": ((NTYPES,), "f"),
    "Time": ((), "f"),
    "Redshift": ((), "f"),
    "BoxSize": ((), "f"),
    "NumFilesPerSnapshot": ((), "i"),
    "Omega0": ((), "f"),
    "OmegaLambda": ((), "f"),
    "HubbleParam": ((), "f"),
}
DATASETS = {  # name: (extra shape after N, kind)
    "Coordinates": ((3,), "f"),
    "Velocities": ((3,), "f"),
    "Masses": ((), "f"),
    "ParticleIDs": ((), "u"),
    "Softening": ((), "f"),
    "ComponentID": ((), "u"),
}
UNITS = ["UnitLength_in_cm", "UnitMass_in_g", "UnitVelocity_in_cm_per_s", "UnitTime_in_s"]
# GADGET-4's metadata in Parameters (pynbody reads it there): name -> required value
# (None: any positive number).
PARAMETERS = {"HubbleParam": 1.0, "Omega0": 0.0, "OmegaLambda": 0.0, "OmegaBaryon": 0.0, "BoxSize": 0.0,
              "ComovingIntegrationOn": 0, "UnitLength_in_cm": None, "UnitMass_in_g": None,
              "UnitVelocity_in_cm_per_s": None}
G_CGS = 4.300917e-6 * 3.085677581491367e21 * 1e5 ** 2 / 1.988409870698051e33  # gcstream's G in cgs
SCALING = ["a_scaling", "h_scaling", "length_scaling", "mass_scaling", "velocity_scaling", "to_cgs"]


def check(path):
    problems = []
    with h5py.File(path, "r") as f:
        if "Header" not in f:
            return ["no Header group"]
        attrs = f["Header"].attrs
        for name, (shape, kind) in HEADER.items():
            if name not in attrs:
                problems.append(f"Header attribute {name} missing")
                continue
            value = np.asarray(attrs[name])
            if value.shape != shape or value.dtype.kind != kind:
                problems.append(f"Header/{name}: shape {value.shape} dtype {value.dtype}, "
                                f"expected shape {shape} kind '{kind}'")
        if problems:
            return problems
        counts = np.asarray(attrs["NumPart_ThisFile"])
        total = np.asarray(attrs["NumPart_Total"]).astype(np.uint64) + \
            (np.asarray(attrs["NumPart_Total_HighWord"]).astype(np.uint64) << np.uint64(32))
        if not np.array_equal(counts.astype(np.uint64), total):
            problems.append(f"NumPart_ThisFile {counts} differs from NumPart_Total {total} (one file)")
        if counts.sum() == 0:
            problems.append("no particles (NumPart_ThisFile is all zero)")
        for t in range(NTYPES):
            group = f"PartType{t}"
            n = int(counts[t])
            if n == 0:
                continue
            if group not in f:
                problems.append(f"{group} missing although NumPart_ThisFile[{t}] = {n}")
                continue
            for name, (extra, kind) in DATASETS.items():
                if name not in f[group]:
                    problems.append(f"{group}/{name} missing")
                    continue
                ds = f[group][name]
                if ds.shape != (n,) + extra or ds.dtype.kind != kind:
                    problems.append(f"{group}/{name}: shape {ds.shape} dtype {ds.dtype}, "
                                    f"expected {(n,) + extra} kind '{kind}'")
                for a in SCALING:
                    if a not in ds.attrs:
                        problems.append(f"{group}/{name}: attribute {a} missing")
            if "Coordinates" in f[group] and not np.all(np.isfinite(f[group]["Coordinates"][()])):
                problems.append(f"{group}/Coordinates has NaN or infinite values")
        if "Units" not in f:
            problems.append("no Units group")
        else:
            for name in UNITS:
                if name not in f["Units"].attrs or not float(f["Units"].attrs[name]) > 0:
                    problems.append(f"Units/{name} missing or not positive")
        if "Parameters" not in f:
            problems.append("no Parameters group")
        else:
            p = f["Parameters"].attrs
            for name in ("Code", "CodeVersion", "G"):
                if name not in p:
                    problems.append(f"Parameters/{name} missing")
            if "Code" in p and str(p["Code"]) != "gcstream":
                problems.append(f"Parameters/Code is {p['Code']!r}, expected 'gcstream'")
            for name, value in PARAMETERS.items():
                if name not in p:
                    problems.append(f"Parameters/{name} missing")
                elif value is None and not float(p[name]) > 0:
                    problems.append(f"Parameters/{name} is not positive")
                elif value is not None and float(p[name]) != value:
                    problems.append(f"Parameters/{name} is {p[name]}, expected {value}")
            # G in the file's own units: with them in cgs it is Newton's G (gcstream's
            # 4.300917e-6 kpc (km/s)^2 / Msun in cgs), so G m / r of stored values is right.
            if "G" in p and all(name in p for name in UNITS[:3]):
                g_cgs = float(p["G"]) * float(p["UnitLength_in_cm"]) * float(p["UnitVelocity_in_cm_per_s"]) ** 2 \
                    / float(p["UnitMass_in_g"])
                if not abs(g_cgs / G_CGS - 1) < 1e-12:
                    problems.append(f"Parameters/G = {p['G']} is not G in the file's units (G in cgs would be "
                                    f"{g_cgs:.6g}, expected {G_CGS:.6g})")
            if "Time_GYR" not in p or abs(float(p["Time_GYR"]) - 0.977792 * float(attrs["Time"])) > \
                    1e-12 * max(1.0, abs(float(attrs["Time"]))):
                problems.append("Parameters/Time_GYR missing or not Header/Time in Gyr")
    return problems


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[2])
        return 2
    try:
        problems = check(sys.argv[1])
    except OSError as e:
        print(f"check_snapshot_layout: cannot open {sys.argv[1]}: {e}")
        return 1
    for p in problems:
        print(f"check_snapshot_layout: {sys.argv[1]}: {p}")
    if not problems:
        print(f"check_snapshot_layout: {sys.argv[1]}: GADGET-4 layout OK")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
