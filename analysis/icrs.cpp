#include "analysis/icrs.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gcstream::analysis {
namespace {

constexpr double rad_per_deg = M_PI / 180.0;  // astropy's u.deg scale
// astropy's Galactocentric defaults (v4.0 and later): the Galactic centre (Sgr A*) in
// ICRS, and the roll that puts the Galactic north pole near +z.
constexpr double galcen_ra_deg = 266.4051, galcen_dec_deg = -28.936175;
constexpr double roll0_deg = 58.5986320306;
constexpr double roll_deg = 0;  // gcstream's observers have no extra roll

// astropy.coordinates.matrix_utilities.rotation_matrix: the passive rotation (of the
// axes, not the vector) by `angle` about axis i (0, 1, 2 for x, y, z).
Mat3 axes_rotation(double angle_rad, int i) {
  const double s = std::sin(angle_rad), c = std::cos(angle_rad);
  const int a1 = (i + 1) % 3, a2 = (i + 2) % 3;
  Mat3 r{};
  r[3 * i + i] = 1;
  r[3 * a1 + a1] = c;
  r[3 * a1 + a2] = s;
  r[3 * a2 + a1] = -s;
  r[3 * a2 + a2] = c;
  return r;
}

Mat3 product(const Mat3& a, const Mat3& b) {
  Mat3 p{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) p[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  return p;
}

}  // namespace

Vec3 IcrsFrame::to_icrs_axes(const Vec3& g) const {
  const Mat3& a = galactocentric_from_icrs;
  return {a[0] * g.x + a[3] * g.y + a[6] * g.z, a[1] * g.x + a[4] * g.y + a[7] * g.z,
          a[2] * g.x + a[5] * g.y + a[8] * g.z};
}

IcrsFrame icrs_frame(const Observer& sun) {
  const Vec3& p = sun.position;
  if (p.y != 0 || !(p.x < 0))
    throw std::runtime_error("observer '" + sun.name + "': the Sun is not on the galactocentric -x axis (y = 0, x < 0); " +
                             "no astropy Galactocentric frame describes it");
  const double galcen_distance = norm(p), z_sun = p.z;
  // The same products in the same order as get_matrix_vectors, so that the rounding is
  // astropy's: R = rot_x(roll0 - roll) rot_y(-dec_gc) rot_z(ra_gc) aligns x with the
  // Galactic centre, H tilts it for the Sun's height above the plane.
  const Mat3 roll = axes_rotation((roll0_deg - roll_deg) * rad_per_deg, 0);
  const Mat3 to_galcen_dec = axes_rotation(-galcen_dec_deg * rad_per_deg, 1);
  const Mat3 to_galcen_ra = axes_rotation(galcen_ra_deg * rad_per_deg, 2);
  const Mat3 r = product(product(roll, to_galcen_dec), to_galcen_ra);
  const Mat3 h = axes_rotation(-std::asin(z_sun / galcen_distance), 1);
  // astropy's Sun offset -H (d, 0, 0) is (-sqrt(d^2 - z^2), 0, z): the observer's position.
  return {product(h, r), sun.position, sun.velocity};
}

SkyDirection sky_direction(const Vec3& xyz) {
  SkyDirection s;
  s.xyz = xyz;
  s.ra_deg = std::atan2(xyz.y, xyz.x) / rad_per_deg;
  if (s.ra_deg < 0) s.ra_deg += 360;
  s.dec_deg = std::atan2(xyz.z, std::hypot(xyz.x, xyz.y)) / rad_per_deg;
  return s;
}

SkyDirection direction_to_icrs(const IcrsFrame& frame, const Vec3& galactocentric_direction) {
  return sky_direction(frame.to_icrs_axes(galactocentric_direction));
}

IcrsAstrometry to_icrs(const IcrsFrame& frame, const Vec3& x, const Vec3& v) {
  const Vec3 r = frame.to_icrs_axes(x - frame.sun_position);
  const Vec3 u = frame.to_icrs_axes(v - frame.sun_velocity);
  IcrsAstrometry a;
  // The angles once, in radians (sky_direction's, which per star would compute them again).
  const double ra = std::atan2(r.y, r.x), dec = std::atan2(r.z, std::hypot(r.x, r.y));
  a.ra_deg = ra / rad_per_deg;
  if (a.ra_deg < 0) a.ra_deg += 360;
  a.dec_deg = dec / rad_per_deg;
  a.distance_kpc = norm(r);
  // The velocity on the local east (increasing RA) and north unit vectors.
  const Vec3 east{-std::sin(ra), std::cos(ra), 0};
  const Vec3 north{-std::sin(dec) * std::cos(ra), -std::sin(dec) * std::sin(ra), std::cos(dec)};
  const double mas_yr_per_kms = 1 / (kms_per_kpc_mas_yr * a.distance_kpc);
  a.pm_ra_cosdec_mas_yr = dot(u, east) * mas_yr_per_kms;
  a.pm_dec_mas_yr = dot(u, north) * mas_yr_per_kms;
  a.radial_velocity_kms = dot(u, r) / a.distance_kpc;
  return a;
}

}  // namespace gcstream::analysis
