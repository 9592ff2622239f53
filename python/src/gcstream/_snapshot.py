"""Snapshots: read_snapshot(path) -> Snapshot, its particles by family as numpy arrays
(astropy Quantities in kpc, km/s, Msun) and its time in Gyr."""
import os

import astropy.units as u
import numpy as np

from . import _gcstream

# GADGET particle type -> family name (io/snapshot.h's Component; other codes' types 0, 2
# and 5 keep their number).
FAMILIES = {0: "parttype0", 1: "dark_matter", 2: "parttype2", 3: "stellar_halo", 4: "cluster", 5: "parttype5"}
_CODES = {name: code for code, name in FAMILIES.items()}


def family_code(name_or_code):
    """The GADGET type of a family name ("cluster", "dark_matter", ...) or type number."""
    if isinstance(name_or_code, (int, np.integer)):
        if 0 <= int(name_or_code) <= 5:
            return int(name_or_code)
    elif name_or_code in _CODES:
        return _CODES[name_or_code]
    raise ValueError(f"unknown particle family {name_or_code!r}: one of {', '.join(_CODES)} or a type 0..5")


class Family:
    """The particles of one family: positions [kpc], velocities [km/s], masses [Msun],
    softenings [kpc] as astropy Quantities, ids as a numpy array. Views of the
    snapshot's arrays (no copy) when the file keeps each family together, as gcstream's
    snapshots do."""

    def __init__(self, name, code, positions, velocities, masses, softenings, ids):
        self.name, self.code = name, code
        self.positions = positions << u.kpc
        self.velocities = velocities << (u.km / u.s)
        self.masses = masses << u.Msun
        self.softenings = softenings << u.kpc
        self.ids = ids

    def __len__(self):
        return len(self.ids)

    def __repr__(self):
        return f"<gcstream.Family {self.name}: {len(self)} particles>"


class Snapshot:
    """A snapshot in the GADGET-4 HDF5 layout (gcstream's own, or another code's).

    time: astropy Quantity in Gyr; families: {name: Family}; parameters: the run's
    "Section:key" -> value (its used parameters); notes: what the reader assumed.
    positions, velocities, masses, softenings, ids, components: every particle, ordered
    by type, as numpy arrays (kpc, km/s, Msun), owned by the snapshot without a copy of
    the C++ reader's data."""

    def __init__(self, path, raw):
        self.path = os.fspath(path)
        self._time = raw["time"]  # internal units, kpc/(km/s)
        self.time = raw["time_gyr"] * u.Gyr
        self.positions = raw["positions"]
        self.velocities = raw["velocities"]
        self.masses = raw["masses"]
        self.softenings = raw["softenings"]
        self.ids = raw["ids"]
        self.components = raw["components"]
        self.parameters = dict(raw["parameters"])
        self._parameter_list = list(raw["parameters"])
        self.notes = list(raw["notes"])
        self.families = {}
        comp = self.components
        for code in np.unique(comp):
            where = np.flatnonzero(comp == code)
            if where[-1] - where[0] + 1 == len(where):  # contiguous: views
                sel = slice(where[0], where[-1] + 1)
            else:
                sel = where
            name = FAMILIES[int(code)]
            self.families[name] = Family(name, int(code), self.positions[sel], self.velocities[sel], self.masses[sel],
                                         self.softenings[sel], self.ids[sel])

    def host_galaxy(self):
        """The host galaxy of the run this snapshot came from (its HostGalaxy
        parameters), None for an isolated run."""
        from ._host import HostGalaxy
        model = self.parameters.get("HostGalaxy:model", "DB98")
        if model == "none":
            return None
        return HostGalaxy(model, self.parameters.get("HostGalaxy:galpot_file") if model == "galpot" else None)

    def galactocentric_frame(self, observer="schoenrich2010"):
        """The observer gcstream's analysis uses for this snapshot as an astropy
        Galactocentric frame: the Sun on its run's host galaxy's circular speed at 8 kpc
        (DB98's for an isolated run), or astropy's v4.0 preset."""
        from ._frames import SUN_RADIUS_KPC, galactocentric_frame
        host = self.host_galaxy()
        from ._host import HostGalaxy
        vc = (host or HostGalaxy("DB98")).circular_speed(SUN_RADIUS_KPC)
        return galactocentric_frame(observer, circular_speed=vc)

    def to_skycoord(self, family=None, observer="schoenrich2010"):
        """The particles (of one family, or all) as an astropy SkyCoord in the run's own
        Galactocentric frame (galactocentric_frame()); .transform_to(ICRS()) gives RA,
        Dec, distance, proper motions and v_los as gcstream's observer sees them."""
        import astropy.coordinates as coord
        part = self if family is None else self[family]
        x = (part.positions if family is not None else self.positions << u.kpc)
        v = (part.velocities if family is not None else self.velocities << (u.km / u.s))
        return coord.SkyCoord(x=x[:, 0], y=x[:, 1], z=x[:, 2], v_x=v[:, 0], v_y=v[:, 1], v_z=v[:, 2],
                              frame=self.galactocentric_frame(observer))

    def __getitem__(self, family):
        name = family if isinstance(family, str) else FAMILIES.get(family, family)
        try:
            return self.families[name]
        except KeyError:
            raise KeyError(f"{self.path}: no {name!r} particles (families: {', '.join(self.families)})") from None

    def __len__(self):
        return len(self.ids)

    def __repr__(self):
        fams = ", ".join(f"{n} {len(f)}" for n, f in self.families.items())
        return f"<gcstream.Snapshot {self.path} t = {self.time:.4g}: {fams}>"


def read_snapshot(path, units=None):
    """Reads a snapshot file. units: what a file without unit attributes is in,
    "gadget" (masses in 1e10 Msun) or "msun" (the CLI's --units); None (the default):
    the file's own, and a file without them is refused (RuntimeError naming it)."""
    if units is not None and units not in ("gadget", "msun"):
        raise ValueError(f"units must be 'gadget', 'msun' or None, not {units!r}")
    return Snapshot(path, _gcstream.read_snapshot(os.fspath(path), units or ""))
