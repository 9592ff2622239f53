"""gcstream's observer frames against astropy's Galactocentric frame and gala's
great-circle frame.

Usage: PYTHON test_frames_astropy.py OBSERVER_DUMP_EXE   (PYTHON: the venv of tools/setup)

3000 particles of a mock stream (an arc at 20-40 kpc) go through gcstream's analysis
(observer_dump: analysis/observer.* and stream_frame.*) for both observer presets and
through astropy with the same solar parameters: heliocentric distance, sky direction and
v_los must agree to 1e-9 relative (directions: 1e-9 rad), the stream frame's
phi1/phi2 must equal gala's GreatCircleICRSFrame for the same pole and origin (1e-9 rad),
and analysis/icrs.h's RA, Dec, distance, proper motions and v_los (unrounded; the
`--export` columns) astropy's ICRS to 1e-8 deg, 1e-8 relative, 1e-6 mas/yr, 1e-6 km/s.
The largest differences are printed.
"""
import subprocess
import sys
import unittest

import astropy.coordinates as coord
import astropy.units as u
import numpy as np
from astropy.coordinates.builtin_frames.galactocentric import get_matrix_vectors
from gala.coordinates import GreatCircleICRSFrame

N = 3000
TOL = 1e-9


def mock_stream(n, seed=17):
    """Positions (kpc) and velocities (km/s) along a tilted arc, galactocentric."""
    rng = np.random.default_rng(seed)
    phase = rng.uniform(-1.2, 1.2, n)
    r = rng.uniform(20, 40, n)
    tilt = np.radians(35)
    ring = np.stack([np.cos(phase), np.sin(phase) * np.cos(tilt), np.sin(phase) * np.sin(tilt)], axis=1)
    along = np.stack([-np.sin(phase), np.cos(phase) * np.cos(tilt), np.cos(phase) * np.sin(tilt)], axis=1)
    pos = r[:, None] * ring + rng.normal(0, 0.3, (n, 3))
    vel = 180 * along + rng.normal(0, 15, (n, 3))
    return pos, vel


def gcstream_view(exe, observer, pos, vel):
    text = "\n".join(" ".join(f"{x:.17g}" for x in row) for row in np.hstack([pos, vel]))
    r = subprocess.run([exe, observer], input=text, capture_output=True, text=True, timeout=120, check=True)
    lines = r.stdout.splitlines()
    sun = np.array(lines[0].split()[1:], dtype=float)
    frame = np.array(lines[1].split()[1:], dtype=float).reshape(3, 3)
    table = np.loadtxt(lines[2:])
    return sun[:3], sun[3:], frame, table


def astropy_frame(observer, sun_pos, sun_vel):
    if observer == "astropy-v4":
        with coord.galactocentric_frame_defaults.set("v4.0"):
            return coord.Galactocentric()
    # schoenrich2010: the Sun in the plane at 8 kpc, gcstream's v_c(R0) + peculiar motion.
    assert sun_pos[1] == 0 and sun_pos[2] == 0
    return coord.Galactocentric(galcen_distance=-sun_pos[0] * u.kpc, z_sun=0 * u.pc, roll=0 * u.deg,
                                galcen_v_sun=coord.CartesianDifferential(sun_vel * u.km / u.s))


def wrap_deg(a):
    return (a + 180) % 360 - 180


class Frames(unittest.TestCase):
    largest = {}

    @classmethod
    def tearDownClass(cls):
        print("\nlargest differences gcstream - astropy/gala:")
        for key, value in sorted(cls.largest.items()):
            print(f"  {key}: {value:.3e}")

    def check_observer(self, observer):
        pos, vel = mock_stream(N)
        sun_pos, sun_vel, frame_rows, table = gcstream_view(sys.argv[1], observer, pos, vel)
        self.assertEqual(table.shape, (N, 13))
        direction, distance, v_los, phi1, phi2 = table[:, :3], table[:, 3], table[:, 4], table[:, 5], table[:, 6]
        ra, dec, icrs_distance, pm_ra_cosdec, pm_dec, radial_velocity = table[:, 7:].T

        gc_frame = astropy_frame(observer, sun_pos, sun_vel)
        gal = coord.SkyCoord(x=pos[:, 0] * u.kpc, y=pos[:, 1] * u.kpc, z=pos[:, 2] * u.kpc,
                             v_x=vel[:, 0] * u.km / u.s, v_y=vel[:, 1] * u.km / u.s, v_z=vel[:, 2] * u.km / u.s,
                             frame=gc_frame)
        icrs = gal.transform_to(coord.ICRS())
        # x_galactocentric = A x_icrs + b: b is the Sun's place in astropy's frame.
        A, b = get_matrix_vectors(gc_frame)
        sun_astropy = b.xyz.to_value(u.kpc)
        icrs_unit = icrs.cartesian.xyz.to_value(u.kpc).T / icrs.distance.to_value(u.kpc)[:, None]

        relative_speed = np.linalg.norm(vel - sun_vel, axis=1)
        diffs = {
            "sun position (kpc)": np.abs(sun_astropy - sun_pos).max(),
            "distance (relative)": np.abs(distance / icrs.distance.to_value(u.kpc) - 1).max(),
            "v_los (relative to |v - v_sun|)":
                (np.abs(v_los - icrs.radial_velocity.to_value(u.km / u.s)) / relative_speed).max(),
            # gcstream's direction taken to ICRS with astropy's rotation; angle to astropy's.
            "sky direction (rad)": np.linalg.norm(direction @ A - icrs_unit, axis=1).max(),
        }
        ra_dec = coord.SkyCoord(coord.CartesianRepresentation((direction @ A).T), frame="icrs")
        diffs["sky separation (rad)"] = ra_dec.separation(icrs).to_value(u.rad).max()

        # The stream frame with the same pole and origin, built by gala in ICRS.
        origin_icrs, pole_icrs = frame_rows[0] @ A, frame_rows[2] @ A
        gala_frame = GreatCircleICRSFrame(
            pole=coord.SkyCoord(coord.CartesianRepresentation(pole_icrs), frame="icrs"),
            origin=coord.SkyCoord(coord.CartesianRepresentation(origin_icrs), frame="icrs"))
        stream = icrs.transform_to(gala_frame)
        diffs["phi1 (rad)"] = np.radians(np.abs(wrap_deg(phi1 - stream.phi1.to_value(u.deg)))).max()
        diffs["phi2 (rad)"] = np.radians(np.abs(phi2 - stream.phi2.to_value(u.deg))).max()

        for key, value in diffs.items():
            self.largest[f"{observer}: {key}"] = value
            self.assertLess(value, TOL, f"{observer}: {key}")

        # gcstream's own Galactocentric -> ICRS (analysis/icrs.h), column by column.
        icrs_diffs = {
            "icrs ra (deg)": (np.abs(wrap_deg(ra - icrs.ra.to_value(u.deg))).max(), 1e-8),
            "icrs dec (deg)": (np.abs(dec - icrs.dec.to_value(u.deg)).max(), 1e-8),
            "icrs distance (relative)": (np.abs(icrs_distance / icrs.distance.to_value(u.kpc) - 1).max(), 1e-8),
            "icrs pm_ra_cosdec (mas/yr)":
                (np.abs(pm_ra_cosdec - icrs.pm_ra_cosdec.to_value(u.mas / u.yr)).max(), 1e-6),
            "icrs pm_dec (mas/yr)": (np.abs(pm_dec - icrs.pm_dec.to_value(u.mas / u.yr)).max(), 1e-6),
            "icrs radial velocity (km/s)":
                (np.abs(radial_velocity - icrs.radial_velocity.to_value(u.km / u.s)).max(), 1e-6),
        }
        for key, (value, tol) in icrs_diffs.items():
            self.largest[f"{observer}: {key}"] = value
            self.assertLess(value, tol, f"{observer}: {key}")
        # The mock stream spans ~140 deg along phi1 and stays near phi2 = 0.
        self.assertGreater(np.ptp(phi1), 90)
        self.assertLess(np.abs(phi2).mean(), 10)

    def test_schoenrich2010(self):
        self.check_observer("schoenrich2010")

    def test_astropy_v4(self):
        self.check_observer("astropy-v4")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
