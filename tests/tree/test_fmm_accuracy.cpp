// The cell-cell solver (FmmSolver) against the double-precision host sum on the tree
// tests' bodies, and its error as a function of its opening angle.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "sim/fmm_solver.h"
#include "support/force_check.h"
#include "support/test_runtime.h"
#include "tree_bodies.h"
#include "units.h"

using namespace gcstream;

namespace {

struct Body {
  const char* name;
  std::function<Particles()> make;
};

}  // namespace

TEST_CASE("fmm agrees with the host direct sum on the tree test bodies", "[tree][fmm]") {
  auto rt = test::runtime();
  FmmSolver fmm(rt);
  const std::vector<Body> bodies = {
      {"Plummer N=4000", [] { return test::plummer_body(4000, 1); }},
      {"Dehnen gamma=1 N=10000", [] { return test::dehnen_body(1.0, 10000, 3); }},
      {"King GC 1000 in subhalo 10000", [] { return test::king_in_subhalo(1000, 10000, 4); }},
      {"thin disk N=10000", [] { return test::thin_disk(10000, 5); }},
      {"identical positions N=3000", [] { return test::with_coincident(3000, 6); }},
      {"mixed N=1", [] { return test::mixed_particles(1, 7); }},
      {"mixed N=2", [] { return test::mixed_particles(2, 8); }},
      {"mixed N=3", [] { return test::mixed_particles(3, 9); }},
      {"mixed N=1000", [] { return test::mixed_particles(1000, 10); }},
      {"mixed N=10000", [] { return test::mixed_particles(10000, 11); }},
  };
  for (const auto& body : bodies) {
    const Particles p = body.make();
    const auto sample = test::sample_indices(p.size(), 1000, 42);
    const auto e = test::errors_on_sample(test::device_forces(fmm, p, units::G), p, units::G, sample);
    std::printf("fmm    %-32s %s\n", body.name, e.summary().c_str());
    INFO(body.name << ": " << e.summary());
    if (p.size() <= 3) {
      // No cell is accepted: the double pair sum alone, with float32 softening lengths.
      CHECK(e.max_acc < 1e-8);
      CHECK(e.max_pot < 1e-8);
    } else {
      CHECK(e.median_acc <= 2e-3);
      CHECK(e.p99_acc <= 1e-2);
      CHECK(e.max_pot < 3e-3);  // (1.4e-3 on the Dehnen body: the tree's bound is 1e-3)
    }
  }
}

TEST_CASE("fmm error decreases monotonically with its opening angle", "[tree][fmm]") {
  auto rt = test::runtime();
  const Particles p = test::king_in_subhalo(1000, 10000, 21);
  const auto sample = test::sample_indices(p.size(), 1500, 3);
  double last_median = INFINITY, last_p99 = INFINITY;
  for (double theta : {0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3}) {
    FmmConfig c;
    c.theta = theta;
    FmmSolver solver(rt, c);
    const auto e = test::errors_on_sample(test::device_forces(solver, p, units::G), p, units::G, sample);
    const auto s = solver.last_stats();
    std::printf("fmm theta=%.1f %s; %.0f pairs + %.1f cells per particle\n", theta, e.summary().c_str(),
                s.particle_interactions, s.cell_interactions);
    INFO("theta " << theta << ": " << e.summary());
    CHECK(e.median_acc < last_median);
    CHECK(e.p99_acc < last_p99);
    last_median = e.median_acc;
    last_p99 = e.p99_acc;
  }
}

TEST_CASE("fmm error falls with the expansion order", "[tree][fmm]") {
  auto rt = test::runtime();
  const Particles p = test::king_in_subhalo(1000, 10000, 23);
  const auto sample = test::sample_indices(p.size(), 1000, 4);
  double last_median = INFINITY, last_p99 = INFINITY;
  for (unsigned order : {2u, 3u, 4u, 5u, 6u}) {
    FmmConfig c;
    c.order = order;
    FmmSolver solver(rt, c);
    const auto e = test::errors_on_sample(test::device_forces(solver, p, units::G), p, units::G, sample);
    std::printf("fmm order=%u theta=%.2f %s\n", order, c.theta, e.summary().c_str());
    INFO("order " << order << ": " << e.summary());
    CHECK(e.median_acc < last_median);
    CHECK(e.p99_acc < last_p99);
    last_median = e.median_acc;
    last_p99 = e.p99_acc;
  }
}
