#include "analysis/centre.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace gcstream::analysis {

Vec3 shrinking_sphere_centre(const Particles& p, double shrink, std::size_t min_particles) {
  if (p.size() == 0) throw std::invalid_argument("shrinking spheres: no particles");
  if (!(shrink > 0 && shrink < 1)) throw std::invalid_argument("shrinking spheres: the shrink factor must lie in (0, 1)");
  // The sphere's members kept contiguous, in index order (the sums' order, so the centre
  // is the one the plain loop over members finds). One pass per shrink: it measures each
  // member's distance, keeps those inside the shrunk radius and sums them, since the
  // radius is the shrunk one unless nobody lies beyond it; then (rarely: an outlier-free
  // sphere) nobody was dropped, and the radius shrinks on past the farthest member before
  // a second pass. The run diagnostics find a subhalo's centre every row, over up to a
  // million particles spread to hundreds of kpc: ~40 shrinks before the first 10% drop.
  const std::size_t n = p.size();
  // Kept per thread between calls: fresh buffers of a million particles every
  // diagnostics row cost page faults (a large subhalo's row spent ~15% in them).
  thread_local std::vector<double> x, y, z, m;
  x.resize(n), y.resize(n), z.resize(n), m.resize(n);
  Vec3 c;
  double mass = 0;
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = p.pos[i].x, y[i] = p.pos[i].y, z[i] = p.pos[i].z, m[i] = p.mass[i];
    c += p.mass[i] * p.pos[i], mass += p.mass[i];
  }
  c *= 1 / mass;
  double radius = 0;
  for (const auto& x : p.pos) radius = std::max(radius, norm(x - c));
  // Keeps the members within `r` of c at the front, in order; their mass-weighted sum.
  // The test is norm(x - c) < r, decided on the squared distance q where q is clearly
  // away from r^2 (margins far above rounding) and by the square root only near it; the
  // farthest distance is sqrt of the largest q (sqrt is monotonic): the same members and
  // sums as with a square root per member, ~20% faster on a large subhalo.
  const auto keep_within = [&](std::size_t members, double r, Vec3& s, double& ms, double& farthest) {
    std::size_t kept = 0;
    s = Vec3{}, ms = 0;
    const double r2 = r * r, inside = r2 * (1 - 1e-12), outside = r2 * (1 + 1e-12);
    double q_max = 0;
    for (std::size_t k = 0; k < members; ++k) {
      const Vec3 d = Vec3{x[k], y[k], z[k]} - c;
      const double q = dot(d, d);
      q_max = std::max(q_max, q);
      if (q < inside || (q <= outside && std::sqrt(q) < r)) {
        s += m[k] * Vec3{x[k], y[k], z[k]}, ms += m[k];
        if (kept != k) x[kept] = x[k], y[kept] = y[k], z[kept] = z[k], m[kept] = m[k];  // no stores before the first drop
        ++kept;
      }
    }
    farthest = std::sqrt(q_max);
    return kept;
  };
  std::size_t members = n;
  while (members > min_particles) {
    Vec3 s;
    double ms = 0, farthest = 0;
    radius *= shrink;
    std::size_t kept = keep_within(members, radius, s, ms, farthest);
    if (farthest < radius) {  // everyone was inside: shrink past the farthest member
      while (farthest < radius && radius > 0) radius *= shrink;
      kept = keep_within(members, radius, s, ms, farthest);
    }
    if (kept < min_particles || ms == 0) break;
    c = (1 / ms) * s;
    members = kept;
  }
  return c;
}

std::vector<double> lagrangian_radii(const Particles& p, const Vec3& centre, const std::vector<double>& fractions) {
  std::vector<std::pair<double, double>> rm(p.size());
  double total = 0;
  for (std::size_t i = 0; i < p.size(); ++i) rm[i] = {norm(p.pos[i] - centre), p.mass[i]}, total += p.mass[i];
  std::sort(rm.begin(), rm.end());
  std::vector<double> out;
  for (double f : fractions) {
    double m = 0;
    double r = rm.empty() ? 0.0 : rm.back().first;
    for (const auto& [ri, mi] : rm) {
      m += mi;
      if (m >= f * total) {
        r = ri;
        break;
      }
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace gcstream::analysis
