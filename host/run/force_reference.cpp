#include "run/force_reference.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/centre.h"

namespace gcstream::run {

std::size_t reference_anchor(const io::Snapshot& s) {
  const std::size_t n = s.particles.size();
  if (n == 0) return 0;
  auto count = [&](io::Component c) { return std::count(s.components.begin(), s.components.end(), c); };
  // The densest system present: the GC, else the subhalo, else everything.
  const bool by_component = count(io::Component::cluster) > 0 || count(io::Component::dark_matter) > 0;
  const io::Component want = count(io::Component::cluster) > 0 ? io::Component::cluster : io::Component::dark_matter;
  std::vector<std::size_t> members;
  Particles p;
  for (std::size_t i = 0; i < n; ++i)
    if (!by_component || s.components[i] == want) {
      members.push_back(i);
      p.push_back(s.particles.pos[i], s.particles.vel[i], s.particles.mass[i], s.particles.softening[i]);
    }
  // The diagnostics' GC-centre parameters: the sphere stops at 5% of the members (>= 50).
  const Vec3 centre = analysis::shrinking_sphere_centre(p, 0.9, std::max<std::size_t>(50, p.size() / 20));
  std::size_t best = members.front();
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < members.size(); ++k) {
    const double d = norm(p.pos[k] - centre);
    if (d < best_d) best_d = d, best = members[k];
  }
  return best;
}

}  // namespace gcstream::run

namespace gcstream::run {

Vec3 ReferenceAnchor::position(cl::Runtime& rt, const DeviceParticles& particles) const {
  cl_double4 x;
  particles.pos.read(rt, &x, 1, index_);
  return {x.s[0], x.s[1], x.s[2]};
}

void ReferenceAnchor::dump(io::Checkpoint& cp) const { cp.integers["ReferenceAnchor"] = static_cast<std::int64_t>(index_); }

void ReferenceAnchor::restore(const io::Checkpoint& cp) {
  if (!cp.has("ReferenceAnchor") || cp.integer("ReferenceAnchor") < 0) {
    choose(cp.state);
    return;
  }
  const std::int64_t i = cp.integer("ReferenceAnchor");
  const std::size_t n = cp.state.particles.size();
  if (i >= static_cast<std::int64_t>(n))
    throw std::runtime_error("cannot read checkpoint '" + cp.source + "': Checkpoint/ReferenceAnchor " +
                             std::to_string(i) + " is not one of the " + std::to_string(n) + " particles");
  index_ = static_cast<std::size_t>(i);
}

}  // namespace gcstream::run
