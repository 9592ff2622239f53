// The run configuration's solver choice: direct for small N, the tree above the threshold.
#include <catch2/catch.hpp>

#include "sim/force_solver_choice.h"
#include "support/test_runtime.h"

using namespace gcstream;

TEST_CASE("auto picks the direct solver for small N and the tree above the threshold", "[tree]") {
  auto rt = test::runtime();
  CHECK(make_force_solver(rt, SolverKind::automatic, 1000)->name() == "direct");
  CHECK(make_force_solver(rt, SolverKind::automatic, tree_threshold + 1)->name() == "tree");
  CHECK(make_force_solver(rt, parse_solver_kind("tree"), 10)->name() == "tree");
  CHECK(make_force_solver(rt, parse_solver_kind("direct"), 1 << 20)->name() == "direct");
  CHECK(make_force_solver(rt, parse_solver_kind("fmm"), 10)->name() == "fmm");
  CHECK_THROWS_WITH(parse_solver_kind("falcon"), Catch::Matchers::Contains("auto, direct, tree or fmm"));
}
