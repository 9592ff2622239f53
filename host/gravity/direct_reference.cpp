#include "gravity/direct_reference.h"

#include <cmath>

namespace gcstream {

ReferenceForces direct_sum_reference(const Particles& p, double G, const std::vector<std::uint32_t>& targets) {
  const std::size_t n = p.size();
  const std::size_t nt = targets.empty() ? n : targets.size();
  ReferenceForces out;
  out.acc.assign(nt, Vec3{});
  out.pot.assign(nt, 0.0);
  for (std::size_t k = 0; k < nt; ++k) {
    const std::size_t i = targets.empty() ? k : targets[k];
    Vec3 a;
    double phi = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const Vec3 d = p.pos[j] - p.pos[i];
      const double e = 0.5 * (p.softening[i] + p.softening[j]);
      const double r2 = dot(d, d) + e * e;
      if (r2 == 0.0) continue;
      const double rinv = 1.0 / std::sqrt(r2);
      const double mr = G * p.mass[j] * rinv;
      a += (mr * rinv * rinv) * d;
      phi -= mr;
    }
    out.acc[k] = a;
    out.pot[k] = phi;
  }
  return out;
}

}  // namespace gcstream
