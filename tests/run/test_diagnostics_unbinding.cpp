// The diagnostics' unbinding keeps the tree above direct_max_particles when the run's
// auto takes the fmm: the subhalo bound masses of every earlier run.
#include <catch2/catch.hpp>

#include "config/run_config.h"
#include "gravity/force_solver_choice.h"
#include "run/diagnostics.h"
#include "support/test_runtime.h"
#include "units.h"

using namespace gcstream;

TEST_CASE("the diagnostics' unbinding takes direct up to direct_max_particles and the tree above", "[run]") {
  const ForceSolverSettings run = ForceSolverSettings::from_config(config::RunConfig());
  REQUIRE(run.choose(run.direct_max_particles + 1) == SolverKind::fmm);  // the run's own auto
  for (const char* solver : {"auto", "fmm", "tree", "direct"}) {
    INFO(solver);
    const auto cfg = config::RunConfig::from_yaml(std::string("Gravity:\n  solver: ") + solver + "\n", "t");
    const run::Diagnostics d(test::runtime(), units::G, ForceSolverSettings::from_config(cfg));
    const ForceSolverSettings& u = d.unbinding_solvers();
    CHECK(u.choose(u.direct_max_particles) == SolverKind::direct);
    CHECK(u.choose(u.direct_max_particles + 1) == SolverKind::tree);
  }
}
