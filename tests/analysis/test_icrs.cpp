#include <catch2/catch.hpp>

#include <cmath>

#include "analysis/icrs.h"
#include "analysis/observer.h"

using namespace gcstream;
using namespace gcstream::analysis;

namespace {

Vec3 row(const Mat3& m, int k) { return {m[3 * k], m[3 * k + 1], m[3 * k + 2]}; }

}  // namespace

TEST_CASE("icrs: astropy's Galactocentric rotation is orthonormal and right-handed", "[analysis][icrs]") {
  for (const Observer& sun : {schoenrich2010_observer(222.06), astropy_v4_observer()}) {
    const Mat3& a = icrs_frame(sun).galactocentric_from_icrs;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) CHECK(dot(row(a, i), row(a, j)) == Approx(i == j ? 1.0 : 0.0).margin(1e-15));
    CHECK(dot(cross(row(a, 0), row(a, 1)), row(a, 2)) == Approx(1.0).epsilon(1e-15));
  }
}

TEST_CASE("icrs: the Sun -> Galactic centre direction is astropy's galcen_coord", "[analysis][icrs]") {
  // Whatever the Sun's height, H tilts x onto the line of sight to the centre, so the
  // centre is at (266.4051, -28.936175) deg for both observers.
  for (const Observer& sun : {schoenrich2010_observer(222.06), astropy_v4_observer()}) {
    const IcrsFrame frame = icrs_frame(sun);
    const SkyDirection centre = direction_to_icrs(frame, (-1 / norm(sun.position)) * sun.position);
    CHECK(centre.ra_deg == Approx(266.4051).epsilon(1e-14));
    CHECK(centre.dec_deg == Approx(-28.936175).epsilon(1e-14));
    CHECK(norm(centre.xyz) == Approx(1.0).epsilon(1e-15));
    const IcrsAstrometry at_centre = to_icrs(frame, {0, 0, 0}, sun.velocity);
    CHECK(at_centre.ra_deg == Approx(266.4051).epsilon(1e-14));
    CHECK(at_centre.dec_deg == Approx(-28.936175).epsilon(1e-14));
    CHECK(at_centre.distance_kpc == Approx(norm(sun.position)).epsilon(1e-15));
  }
}

TEST_CASE("icrs: galactocentric +z is astropy's Galactocentric north pole", "[analysis][icrs]") {
  // The expected values are astropy 8.0.3's, computed once in build/python-venv:
  // A, _ = get_matrix_vectors(Galactocentric(galcen_distance=8 * u.kpc, z_sun=0 * u.pc,
  // roll=0 * u.deg)); the RA and Dec of A.T @ (0, 0, 1). (Galactic's b = 90 deg,
  // (192.85948, 27.12825), is 4e-4 deg away: roll0 is astropy's fit to it.)
  const SkyDirection pole = direction_to_icrs(icrs_frame(schoenrich2010_observer(222.06)), {0, 0, 1});
  CHECK(pole.ra_deg == Approx(192.859606642252).margin(1e-9));
  CHECK(pole.dec_deg == Approx(27.128278467181).margin(1e-9));
}

TEST_CASE("icrs: proper motions and v_los are the motion relative to the Sun", "[analysis][icrs]") {
  const Observer sun = astropy_v4_observer();
  const IcrsFrame frame = icrs_frame(sun);
  const Vec3 x{12.0, -5.0, 20.0};
  // At rest relative to the Sun: no proper motion, no v_los.
  const IcrsAstrometry still = to_icrs(frame, x, sun.velocity);
  CHECK(still.pm_ra_cosdec_mas_yr == Approx(0).margin(1e-12));
  CHECK(still.pm_dec_mas_yr == Approx(0).margin(1e-12));
  CHECK(still.radial_velocity_kms == Approx(0).margin(1e-12));
  CHECK(still.distance_kpc == Approx(norm(x - sun.position)).epsilon(1e-15));
  // Receding along the line of sight at 30 km/s, plus 100 km/s across it: v_los 30 and
  // |pm| = 100 / (k d) mas/yr.
  const Vec3 n = (1 / norm(x - sun.position)) * (x - sun.position);
  const Vec3 across = (1 / norm(cross(n, {0, 0, 1}))) * cross(n, {0, 0, 1});
  const IcrsAstrometry moving = to_icrs(frame, x, sun.velocity + 30.0 * n + 100.0 * across);
  CHECK(moving.radial_velocity_kms == Approx(30).epsilon(1e-13));
  CHECK(std::hypot(moving.pm_ra_cosdec_mas_yr, moving.pm_dec_mas_yr) ==
        Approx(100 / (kms_per_kpc_mas_yr * moving.distance_kpc)).epsilon(1e-13));
  CHECK(moving.ra_deg == Approx(still.ra_deg).epsilon(1e-15));
}

TEST_CASE("icrs: an observer off the galactocentric -x axis is refused", "[analysis][icrs]") {
  Observer off = schoenrich2010_observer(222.06);
  off.position = {-8, 0.1, 0};
  CHECK_THROWS_WITH(icrs_frame(off), Catch::Contains("not on the galactocentric -x axis"));
  off.position = {8, 0, 0};
  CHECK_THROWS_WITH(icrs_frame(off), Catch::Contains("schoenrich2010"));
}
