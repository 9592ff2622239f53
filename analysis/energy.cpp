#include "analysis/energy.h"

#include <stdexcept>

namespace gcstream::analysis {

Budget kinematic_budget(const Particles& p) {
  Budget b;
  for (std::size_t i = 0; i < p.size(); ++i) {
    b.kinetic += 0.5 * p.mass[i] * dot(p.vel[i], p.vel[i]);
    b.momentum += p.mass[i] * p.vel[i];
    b.angular_momentum += p.mass[i] * cross(p.pos[i], p.vel[i]);
  }
  return b;
}

Budget energy_budget(const Particles& p, const std::vector<double>& potential) {
  if (potential.size() != p.size()) throw std::invalid_argument("energy_budget: one potential per particle needed");
  Budget b = kinematic_budget(p);
  for (std::size_t i = 0; i < p.size(); ++i) b.potential += 0.5 * p.mass[i] * potential[i];
  return b;
}

}  // namespace gcstream::analysis
