// Degenerate input is refused with a clear message instead of hanging or returning garbage.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "gravity/fmm_solver.h"
#include "gravity/tree_solver.h"
#include "support/force_check.h"
#include "support/test_runtime.h"
#include "units.h"

using namespace gcstream;
using Catch::Matchers::Contains;

TEST_CASE("tree and fmm refuse degenerate input with a clear error", "[tree][fmm]") {
  auto rt = test::runtime();
  TreeSolver tree(rt);
  FmmSolver fmm(rt);
  const Particles good = test::mixed_particles(500, 41);
  for (ForceSolver* s : {static_cast<ForceSolver*>(&tree), static_cast<ForceSolver*>(&fmm)}) {
    ForceSolver& solver = *s;
    INFO(solver.name());

    Particles one_point = good;
    for (auto& x : one_point.pos) x = Vec3{1, 2, 3};
    CHECK_THROWS_WITH(test::device_forces(solver, one_point, units::G), Contains("at one point"));

    Particles nan = good;
    nan.pos[17].y = std::nan("");
    CHECK_THROWS_WITH(test::device_forces(solver, nan, units::G), Contains("NaN or infinite"));

    Particles inf = good;
    inf.pos[3].z = INFINITY;
    inf.mass[9] = -INFINITY;
    CHECK_THROWS_WITH(test::device_forces(solver, inf, units::G), Contains("2 of 500 particles"));

    Particles massless = good;
    for (auto& m : massless.mass) m = 0;
    CHECK_THROWS_WITH(test::device_forces(solver, massless, units::G), Contains("total mass"));

    // The moments recover masses from the sources' G m.
    CHECK_THROWS_WITH(test::device_forces(solver, good, 0.0), Contains("G must be positive"));

    // The solver is still usable afterwards.
    const auto e = test::compare_with_reference(solver, good, units::G);
    INFO(e.summary());
    CHECK(e.median_acc <= 1e-3);
  }
  CHECK_THROWS_AS(TreeConfig{-0.1}.resolved(rt->info()), std::invalid_argument);
  CHECK_THROWS_WITH(FmmConfig{0.0}.resolved(rt->info()), Contains("theta"));
  FmmConfig bad_order;
  bad_order.order = 9;
  CHECK_THROWS_WITH(bad_order.resolved(rt->info()), Contains("order"));
  FmmConfig bad_sources;
  bad_sources.source_order = 4;
  CHECK_THROWS_WITH(bad_sources.resolved(rt->info()), Contains("source order"));
  for (double target_theta : {0.0, -0.5, 1.5}) {
    FmmConfig bad_target;
    bad_target.target_theta = target_theta;
    CHECK_THROWS_WITH(bad_target.resolved(rt->info()), Contains("target theta"));
  }
}

TEST_CASE("tree and fmm handle a lone particle and massless particles among massive ones", "[tree][fmm]") {
  auto rt = test::runtime();
  TreeSolver tree(rt);
  FmmSolver fmm(rt);
  for (ForceSolver* s : {static_cast<ForceSolver*>(&tree), static_cast<ForceSolver*>(&fmm)}) {
    ForceSolver& solver = *s;
    INFO(solver.name());
    Particles lone;
    lone.push_back({0.1, 0.2, 0.3}, {}, 10.0, 0.0);
    const auto f = test::device_forces(solver, lone, units::G);
    CHECK(f[0].s[0] == 0.0);
    CHECK(f[0].s[3] == 0.0);

    Particles p = test::mixed_particles(2000, 43);
    for (std::size_t i = 0; i < p.size(); i += 3) p.mass[i] = 0;  // tracers
    const auto e = test::compare_with_reference(solver, p, units::G);
    std::printf("%-6s with massless tracers          %s\n", solver.name().c_str(), e.summary().c_str());
    CHECK(e.median_acc <= 1e-3);
    CHECK(e.p99_acc <= 1e-2);
  }
}

TEST_CASE("tree and fmm: coincident point masses (zero softening, r = 0) contribute nothing, as on the host",
          "[tree][fmm]") {
  auto rt = test::runtime();
  Particles p = test::mixed_particles(2000, 47);
  for (std::size_t i = 0; i < 200; ++i) p.softening[i] = 0.0;
  for (std::size_t k = 0; k < 50; ++k) p.pos[2 * k + 1] = p.pos[2 * k];  // 50 unsoftened pairs at r = 0
  std::vector<std::uint32_t> sample(100);
  for (std::uint32_t i = 0; i < 100; ++i) sample[i] = i;
  for (double theta : {0.0, 0.9}) {  // 0 opens every cell: the particle path alone, exact
    TreeConfig c;
    c.theta = theta;
    TreeSolver solver(rt, c);
    const auto e = test::errors_on_sample(test::device_forces(solver, p, units::G), p, units::G, sample);
    std::printf("tree   theta=%.1f coincident point masses %s\n", theta, e.summary().c_str());
    INFO("theta " << theta << ": " << e.summary());
    CHECK(e.max_acc < (theta == 0.0 ? 1e-4 : 1e-2));
    CHECK(e.max_pot < (theta == 0.0 ? 1e-5 : 1e-3));
  }
  FmmSolver fmm(rt);
  const auto e = test::errors_on_sample(test::device_forces(fmm, p, units::G), p, units::G, sample);
  std::printf("fmm    coincident point masses        %s\n", e.summary().c_str());
  CHECK(e.max_acc < 1e-2);
  CHECK(e.max_pot < 1e-3);
}
