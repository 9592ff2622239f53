#pragma once
// Placing a system on an orbit: circular velocities, apsides, orbits of given
// eccentricity and random launch directions.
#include <cstddef>
#include <limits>
#include <vector>

#include "orbit/orbit_integrator.h"
#include "potential/potential.h"
#include "util/rng.h"
#include "util/vec3.h"

namespace gcstream::orbit {

// Velocity of the circular orbit through `position`, moving along `tangent` (only its part
// perpendicular to `position` is used, normalised). Speed sqrt(r |a_r|) with a_r = a . x/r
// the radial component of the acceleration at the point: exact anywhere in a spherical
// potential, and in the z = 0 plane of an axisymmetric one (tangent in that plane);
// elsewhere an approximation that ignores the non-radial force. Throws
// std::invalid_argument for x = 0, a tangent that is zero or parallel to x, or a force
// that is not attractive there.
Vec3 circular_velocity_vector(const potential::Potential& pot, const Vec3& position, const Vec3& tangent);

// A radial turning point: a zero of x . v (spherical radius r = |x| stationary).
struct TurningPoint {
  double t;          // time since the start
  PhaseSpace w;      // state there
  double r;          // |x|
  bool pericentre;   // r has a minimum (x . v goes from < 0 to > 0), else a maximum
};

// The turning points within `duration` (either sign), at most max_count of them, each
// located by Brent's method on x . v of re-integrations of the step that brackets it.
// A start that is itself a turning point (|x . v| <= 1e-12 |x||v|) is not reported.
std::vector<TurningPoint> turning_points(const potential::Potential& pot, const PhaseSpace& start, double duration,
                                         const OrbitOptions& opts = {},
                                         std::size_t max_count = std::numeric_limits<std::size_t>::max());

struct Apsides {
  double r_peri, r_apo;  // kpc
  double t_peri, t_apo;  // times of the first pericentre and apocentre after the start
};

// The first pericentre and first apocentre after `start` within max_duration (> 0): the
// apsides of an orbit in a spherical potential, of the first radial oscillation otherwise.
// A start at a turning point counts as that apside (t = 0). Throws std::runtime_error if
// either is not reached.
Apsides find_apsides(const potential::Potential& pot, const PhaseSpace& start, double max_duration,
                     const OrbitOptions& opts = {});

struct EccentricOrbit {
  PhaseSpace start;      // at apocentre, velocity along the tangent
  double r_peri, r_apo;  // achieved apsides (r_apo = |apocentre|)
  double e;              // achieved (r_apo - r_peri) / (r_apo + r_peri)
};

// An orbit with apocentre at `apocentre` and tangential launch along `tangent` (its part
// perpendicular to the position, normalised) whose pericentre gives eccentricity
// e = (r_apo - r_peri)/(r_apo + r_peri), e in [0, 1); e = 0 gives the circular velocity.
// The speed is found by Brent's method on [0, v_circ] (relative tolerance ~1e-12), the
// pericentre by integrating to the first turning point. Meant for spherical potentials
// (and the plane of an axisymmetric one). Throws std::invalid_argument for bad input.
EccentricOrbit eccentric_orbit(const potential::Potential& pot, const Vec3& apocentre, const Vec3& tangent, double e,
                               const OrbitOptions& opts = {});

// A direction uniform on the unit sphere.
Vec3 random_unit_vector(Rng& rng);
// A unit vector perpendicular to n, uniform in angle in that plane; n must be non-zero.
Vec3 random_perpendicular(Rng& rng, const Vec3& n);

}  // namespace gcstream::orbit
