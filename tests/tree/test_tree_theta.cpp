// How the tree's error depends on the opening angle.
#include <catch2/catch.hpp>
#include <cstdio>

#include "gravity/direct_solver.h"
#include "gravity/tree_solver.h"
#include "support/force_check.h"
#include "support/test_runtime.h"
#include "tree_bodies.h"
#include "units.h"

using namespace gcstream;

TEST_CASE("tree error decreases monotonically as theta decreases", "[tree]") {
  auto rt = test::runtime();
  const Particles p = test::king_in_subhalo(2000, 20000, 21);
  const auto sample = test::sample_indices(p.size(), 1500, 3);
  double last_median = INFINITY, last_p99 = INFINITY;
  for (double theta : {0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2}) {
    TreeConfig c;
    c.theta = theta;
    TreeSolver solver(rt, c);
    const auto e = test::errors_on_sample(test::device_forces(solver, p, units::G), p, units::G, sample);
    const auto s = solver.last_stats();
    std::printf("tree theta=%.1f %s; %.0f interactions per particle\n", theta, e.summary().c_str(), s.interactions());
    INFO("theta " << theta << ": " << e.summary());
    CHECK(e.median_acc < last_median);
    CHECK(e.p99_acc < last_p99);
    last_median = e.median_acc;
    last_p99 = e.p99_acc;
  }
}

TEST_CASE("tree with theta -> 0 reproduces the direct sum to float precision", "[tree]") {
  auto rt = test::runtime();
  DirectSolver direct(rt);
  const Particles p = test::king_in_subhalo(500, 4000, 22);
  const auto ref = test::device_forces(direct, p, units::G);
  for (double theta : {0.0, 1e-4}) {
    TreeConfig c;
    c.theta = theta;
    TreeSolver tree(rt, c);
    const auto got = test::device_forces(tree, p, units::G);
    double worst_acc = 0, worst_pot = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3 a{got[i].s[0], got[i].s[1], got[i].s[2]}, b{ref[i].s[0], ref[i].s[1], ref[i].s[2]};
      worst_acc = std::max(worst_acc, norm(a - b) / norm(b));
      worst_pot = std::max(worst_pot, std::fabs(got[i].s[3] - ref[i].s[3]) / std::fabs(ref[i].s[3]));
    }
    const auto e = test::errors_on_sample(got, p, units::G, test::sample_indices(p.size(), 1000, 1));
    std::printf("tree theta=%g vs direct kernel: max acc diff %.2e, max pot diff %.2e; vs host: %s\n", theta,
                worst_acc, worst_pot, e.summary().c_str());
    CHECK(tree.last_stats().cell_interactions == 0);
    CHECK(worst_acc < 1e-5);
    CHECK(worst_pot < 1e-6);
    CHECK(e.max_acc < 1e-4);
  }
}
