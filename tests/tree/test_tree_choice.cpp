// The run configuration's solver choice: direct up to Gravity:direct_max_particles, the fmm above.
#include <catch2/catch.hpp>

#include "config/run_config.h"
#include "gravity/force_solver_choice.h"
#include "support/test_runtime.h"

using namespace gcstream;

TEST_CASE("auto picks the direct solver up to direct_max_particles and the fmm above", "[tree]") {
  auto rt = test::runtime();
  ForceSolverSettings s = ForceSolverSettings::from_config(config::RunConfig());
  REQUIRE(s.kind == SolverKind::automatic);
  CHECK(make_force_solver(rt, s, s.direct_max_particles)->name() == "direct");
  CHECK(make_force_solver(rt, s, s.direct_max_particles + 1)->name() == "fmm");
  s = ForceSolverSettings::from_config(config::RunConfig::from_yaml("Gravity:\n  direct_max_particles: 100\n", "t"));
  CHECK(s.choose(100) == SolverKind::direct);
  CHECK(s.choose(101) == SolverKind::fmm);
  s.above_direct = SolverKind::tree;  // as the diagnostics' unbinding sets it
  CHECK(s.choose(100) == SolverKind::direct);
  CHECK(s.choose(101) == SolverKind::tree);
  s.kind = parse_solver_kind("tree");
  CHECK(make_force_solver(rt, s, 10)->name() == "tree");
  s.kind = parse_solver_kind("direct");
  CHECK(make_force_solver(rt, s, 1 << 20)->name() == "direct");
  s.kind = parse_solver_kind("fmm");
  CHECK(make_force_solver(rt, s, 10)->name() == "fmm");
  CHECK_THROWS_WITH(parse_solver_kind("falcon"), Catch::Matchers::Contains("auto, direct, tree or fmm"));
}

TEST_CASE("the Gravity section's fmm keys reach the fmm's config, and its defaults are the solver's own", "[tree]") {
  const ForceSolverSettings defaults = ForceSolverSettings::from_config(config::RunConfig());
  const FmmConfig library;
  CHECK(defaults.fmm.theta == 1.0);
  CHECK(defaults.fmm.target_theta == library.target_theta);
  CHECK(defaults.fmm.refit_max_fraction == library.refit_max_fraction);
  const auto cfg = config::RunConfig::from_yaml(
      "Gravity:\n  fmm_theta: 0.7\n  fmm_target_theta: 0.5\n  fmm_refit_max_fraction: 0.05\n", "t");
  const ForceSolverSettings s = ForceSolverSettings::from_config(cfg);
  CHECK(s.fmm.theta == 0.7);
  CHECK(s.fmm.target_theta == 0.5);
  CHECK(s.fmm.refit_max_fraction == 0.05);
  CHECK_THROWS_WITH(config::RunConfig::from_yaml("Gravity:\n  fmm_refit_max_fraction: 1.5\n", "t").validate(),
                    Catch::Matchers::Contains("fmm_refit_max_fraction"));
}
