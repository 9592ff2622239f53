// The run's float32 reference point stays with the GC when its first star is stripped.
#include <catch2/catch.hpp>
#include <cstdio>

#include "ic/king.h"
#include "run/force_reference.h"
#include "gravity/direct_solver.h"
#include "support/force_check.h"
#include "support/test_runtime.h"
#include "units.h"

using namespace gcstream;

namespace {

test::ForceErrors direct_errors(DirectSolver& solver, const Particles& p, const Vec3& reference,
                                const std::vector<std::uint32_t>& sample) {
  auto rt = test::runtime();
  DeviceParticles dp(*rt, p);
  gcstream::cl::DeviceArray<cl_double4> acc(*rt, p.size(), "accelerations");
  solver.compute(dp, ActiveSet::everyone(*rt, p.size()), reference, units::G, acc);
  return test::errors_on_sample(acc.read(*rt), p, units::G, sample);
}

}  // namespace

TEST_CASE("the force reference follows the GC's centre, not its first star, when that star is 30 kpc away",
          "[sim][reference]") {
  // A 2000-star King GC (2 pc softening) 60 kpc from the Galactic centre whose first
  // star has been stripped 30 kpc along the orbit, as a third of SCu's stars are.
  ic::KingParams k;
  k.mass = 1e4;
  io::Snapshot s;
  s.particles = ic::sample(ic::KingModel(k), 5, 2000);
  for (auto& x : s.particles.pos) x += Vec3{60, 0, 0};
  s.particles.pos[0] += Vec3{0, 30, 0};
  s.components.assign(s.particles.size(), io::Component::cluster);
  s.ids.resize(s.particles.size());

  const std::size_t anchor = run::reference_anchor(s);
  CHECK(anchor != 0);
  CHECK(norm(s.particles.pos[anchor] - Vec3{60, 0, 0}) < 0.02);  // within the GC's core

  std::vector<std::uint32_t> stars;  // the GC, not the stripped star
  for (std::uint32_t i = 1; i < s.particles.size(); ++i) stars.push_back(i);
  DirectSolver solver(test::runtime());
  const auto at_anchor = direct_errors(solver, s.particles, s.particles.pos[anchor], stars);
  const auto at_first = direct_errors(solver, s.particles, s.particles.pos[0], stars);
  std::printf("GC forces, reference at the chosen anchor: %s\n", at_anchor.summary().c_str());
  std::printf("GC forces, reference at the first star 30 kpc away: %s\n", at_first.summary().c_str());
  CHECK(at_anchor.median_acc < 1e-6);
  CHECK(at_anchor.max_acc < 1e-5);
  // The test can tell: a reference 30 kpc away costs float32 precision.
  CHECK(at_first.median_acc > 30 * at_anchor.median_acc);
}
