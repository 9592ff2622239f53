#include "ic/placement.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "orbit/orbit_setup.h"
#include "util/rng.h"

namespace gcstream::ic {

orbit::PhaseSpace host_orbit_start(const potential::Potential& host, const HostOrbitSpec& spec) {
  if (!(spec.radius > 0)) throw std::invalid_argument("host orbit radius must be > 0 kpc");
  if (!(spec.eccentricity >= 0 && spec.eccentricity < 1))
    throw std::invalid_argument("host orbit eccentricity must be in [0, 1), got " + std::to_string(spec.eccentricity));
  Rng rng(spec.seed, 0x0123);
  const Vec3 dir = orbit::random_unit_vector(rng);
  const Vec3 tangent = orbit::random_perpendicular(rng, dir);
  const Vec3 x = spec.radius * dir;
  if (spec.eccentricity == 0) return {x, orbit::circular_velocity_vector(host, x, tangent)};
  return orbit::eccentric_orbit(host, x, tangent, spec.eccentricity).start;
}

orbit::PhaseSpace cluster_start_in_subhalo(const potential::Potential& subhalo, double r_p, double v_t,
                                           const Vec3& plane_normal, double r_max, std::uint64_t seed,
                                           const Vec3& along) {
  if (!(r_p > 0) || !(r_p < r_max))
    throw std::invalid_argument("r_p must be in (0, " + std::to_string(r_max) + ") kpc (inside the sampled subhalo), got " +
                                std::to_string(r_p));
  const double v_esc = std::sqrt(2 * -subhalo.potential({r_p, 0, 0}));
  if (!(std::fabs(v_t) < v_esc))
    throw std::invalid_argument("|v_t| must be below the local escape speed " + std::to_string(v_esc) +
                                " km/s at r_p, got " + std::to_string(v_t));
  const double nn = norm(plane_normal);
  if (!(nn > 0)) throw std::invalid_argument("the subhalo's orbital plane needs a non-zero normal");
  const Vec3 n = (1 / nn) * plane_normal;
  Rng rng(seed, 0x4567);
  Vec3 dir = orbit::random_perpendicular(rng, n);  // in the orbital plane
  if (norm(along) > 0) {
    const Vec3 in_plane = along - dot(along, n) * n;
    if (!(norm(in_plane) > 1e-9 * norm(along))) throw std::invalid_argument("the GC's launch direction lies along the orbit's normal");
    dir = (1 / norm(in_plane)) * in_plane;
  }
  // n x dir is the prograde tangent: (dir x (n x dir)) = n, so L = r_p v_t n.
  const Vec3 tangent = cross(n, dir);
  return {r_p * dir, v_t * tangent};
}

void shift_to(Particles& p, const orbit::PhaseSpace& to) {
  Vec3 mv;
  double m = 0;
  for (std::size_t i = 0; i < p.size(); ++i) mv += p.mass[i] * p.vel[i], m += p.mass[i];
  const Vec3 v0 = m > 0 ? (1 / m) * mv : Vec3{};
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.pos[i] += to.x;
    p.vel[i] += to.v - v0;
  }
}

}  // namespace gcstream::ic
