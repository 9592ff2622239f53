#pragma once
// Galactocentric -> ICRS for an analysis::Observer, in astropy's Galactocentric
// convention (astropy.coordinates.builtin_frames.galactocentric.get_matrix_vectors), so
// that RA, Dec, proper motions and v_los here are those of
// SkyCoord(x, v, frame=gcstream.galactocentric_frame(observer)).transform_to(ICRS()).
// Used for the ICRS columns of `gcstream analyze --export` and the frame's "icrs" record.
#include "analysis/linalg.h"
#include "analysis/observer.h"

namespace gcstream::analysis {

// astropy's Galactocentric frame for `sun`: x_galactocentric = A x_icrs + sun.position,
// v_galactocentric = A v_icrs + sun.velocity (ICRS barycentric, the Sun at its origin).
struct IcrsFrame {
  Mat3 galactocentric_from_icrs{};  // astropy's A, row-major
  Vec3 sun_position, sun_velocity;  // galactocentric kpc, km/s

  // A^T v: a galactocentric vector's components along the ICRS axes.
  Vec3 to_icrs_axes(const Vec3& galactocentric) const;
};

// The frame of an observer on the galactocentric -x axis, possibly above the plane
// (galcen_distance = |position|, z_sun = position.z, roll 0, astropy's galcen_coord).
// Throws a one-line std::runtime_error for a Sun off the x-z plane or at x >= 0, which
// no Galactocentric frame describes.
IcrsFrame icrs_frame(const Observer& sun);

struct SkyDirection {
  double ra_deg = 0, dec_deg = 0;  // ra in [0, 360)
  Vec3 xyz;                        // the vector in ICRS axes, not renormalised
};
// A galactocentric unit vector (a heliocentric direction, a pole) seen in ICRS.
SkyDirection direction_to_icrs(const IcrsFrame& frame, const Vec3& galactocentric_direction);
// RA and Dec of a vector given in ICRS axes (need not be unit).
SkyDirection sky_direction(const Vec3& icrs_xyz);

// What astropy's ICRS gives for one particle.
struct IcrsAstrometry {
  double ra_deg = 0, dec_deg = 0, distance_kpc = 0;
  double pm_ra_cosdec_mas_yr = 0, pm_dec_mas_yr = 0;
  double radial_velocity_kms = 0;  // barycentric = relative to the Sun, positive receding
};
// x galactocentric kpc, v km/s (a particle at the Sun itself has no direction: NaN).
IcrsAstrometry to_icrs(const IcrsFrame& frame, const Vec3& x, const Vec3& v);

// km/s per (kpc mas/yr): 1 au per Julian year, astropy's unit conversion.
inline constexpr double kms_per_kpc_mas_yr = 4.740470463533348;

}  // namespace gcstream::analysis
