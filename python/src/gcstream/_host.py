"""gcstream.HostGalaxy: the host galaxy's potential and force at any points, as a run
builds it (DB98 model 1, or a GalPot file)."""
import os

import astropy.units as u
import numpy as np

from . import _gcstream
from ._units import rows3, value_in

_ACC = u.km**2 / u.s**2 / u.kpc


class HostGalaxy:
    """HostGalaxy("DB98") (the built-in Dehnen & Binney 1998 model 1, gcstream's default)
    or HostGalaxy("galpot", "FILE.Tpot") / HostGalaxy("FILE.Tpot") (a GalPot parameter
    file). Points are (N, 3) or (3,) galactocentric positions in kpc or a Quantity."""

    def __init__(self, model="DB98", galpot_file=None):
        model = os.fspath(model)
        if model not in ("DB98", "galpot", "none") and galpot_file is None:
            model, galpot_file = "galpot", model
        self.model = model
        self._host = _gcstream.HostGalaxy(model, "" if galpot_file is None else os.fspath(galpot_file))
        self.label = self._host.label

    def _points(self, xyz):
        pts = rows3(xyz, u.kpc, "xyz")
        return pts, np.ndim(value_in(xyz, u.kpc, "xyz")) == 1

    def potential(self, xyz):
        """Phi at the points [(km/s)^2], zero at infinity."""
        pts, single = self._points(xyz)
        phi = self._host.potential(pts) << (u.km / u.s) ** 2
        return phi[0] if single else phi

    def acceleration(self, xyz):
        """-grad Phi at the points [(km/s)^2 / kpc], shape (N, 3)."""
        pts, single = self._points(xyz)
        acc = self._host.acceleration(pts) << _ACC
        return acc[0] if single else acc

    def circular_speed(self, R):
        """sqrt(R dPhi/dR) in the plane z = 0 at cylindrical radii R [kpc] [km/s]."""
        r = np.atleast_1d(value_in(R, u.kpc, "R"))
        v = self._host.circular_speed(np.ascontiguousarray(r, dtype=np.float64)) << (u.km / u.s)
        return v[0] if np.ndim(value_in(R, u.kpc, "R")) == 0 else v

    def __repr__(self):
        return f"<gcstream.HostGalaxy {self.label}>"
