"""The observer and the stream frame of gcstream's analysis as astropy and gala frames:
galactocentric_frame() (an astropy Galactocentric with gcstream's solar parameters),
stream_frame() (gala's GreatCircleICRSFrame with the analysis' pole and origin in ICRS)."""
import astropy.coordinates as coord
import astropy.units as u
import numpy as np

SUN_RADIUS_KPC = 8.0  # analysis/run_host.h: the default observer's galactocentric radius
PECULIAR_KMS = (11.1, 12.24, 7.25)  # Schoenrich, Binney & Dehnen (2010), analysis/observer.h


def galactocentric_frame(observer="schoenrich2010", circular_speed=None):
    """gcstream's observer as an astropy Galactocentric frame.

    observer: "schoenrich2010" (gcstream's default: the Sun at (-8, 0, 0) kpc in the
    plane, z_sun = 0, roll 0, moving at (11.1, v_c(8 kpc) + 12.24, 7.25) km/s on the run's
    host galaxy's circular speed `circular_speed`, DB98's when None), "astropy-v4"
    (astropy's v4.0 preset), or the "observer" record of an analyze report (its
    position_kpc and velocity_kms)."""
    if isinstance(observer, dict):
        name = observer.get("name")
        if name == "astropy-v4":
            observer = "astropy-v4"
        else:
            pos, vel = np.asarray(observer["position_kpc"]), np.asarray(observer["velocity_kms"])
            if pos[1] != 0 or pos[2] != 0:
                raise ValueError(f"observer {name!r}: the Sun is not on the x axis; no Galactocentric frame of gcstream's")
            return coord.Galactocentric(galcen_distance=-pos[0] * u.kpc, z_sun=0 * u.pc, roll=0 * u.deg,
                                        galcen_v_sun=coord.CartesianDifferential(vel * u.km / u.s))
    if observer == "astropy-v4":
        with coord.galactocentric_frame_defaults.set("v4.0"):
            return coord.Galactocentric()
    if observer != "schoenrich2010":
        raise ValueError(f"observer must be schoenrich2010, astropy-v4 or an analyze report's record, not {observer!r}")
    if circular_speed is None:
        from ._host import HostGalaxy
        circular_speed = HostGalaxy("DB98").circular_speed(SUN_RADIUS_KPC)
    vc = u.Quantity(circular_speed, u.km / u.s).to_value(u.km / u.s)
    vel = np.array([PECULIAR_KMS[0], vc + PECULIAR_KMS[1], PECULIAR_KMS[2]])
    return coord.Galactocentric(galcen_distance=SUN_RADIUS_KPC * u.kpc, z_sun=0 * u.pc, roll=0 * u.deg,
                                galcen_v_sun=coord.CartesianDifferential(vel * u.km / u.s))


def stream_frame(report, snapshot=-1):
    """The stream frame of an analyze report's snapshot as gala's GreatCircleICRSFrame,
    with its pole and phi1 = 0 direction in ICRS: the frame's "icrs" record (gcstream's
    own Galactocentric -> ICRS, analysis/icrs.h), or for a report without one (written
    before it) the rows of the frame's rotation (galactocentric axes) taken to ICRS with
    the report's observer's Galactocentric frame. phi1, phi2 in it are gcstream's
    (tests/python/test_frames_astropy.py checks the two agree to 1e-9 rad)."""
    from gala.coordinates import GreatCircleICRSFrame
    frame = report["snapshots"][snapshot]["frame"]
    if "icrs" in frame:
        origin, pole = (np.asarray(frame["icrs"][key]["xyz"], dtype=float) for key in ("origin", "pole"))
    else:
        from astropy.coordinates.builtin_frames.galactocentric import get_matrix_vectors
        rows = np.asarray(frame["rotation"], dtype=float).reshape(3, 3)
        A, _ = get_matrix_vectors(galactocentric_frame(report["observer"]))
        origin, pole = rows[0] @ A, rows[2] @ A
    return GreatCircleICRSFrame(pole=coord.SkyCoord(coord.CartesianRepresentation(pole), frame="icrs"),
                                origin=coord.SkyCoord(coord.CartesianRepresentation(origin), frame="icrs"))
