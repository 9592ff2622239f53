// The cell-cell solver on active subsets computes only the active particles (the
// bitwise equality with a full evaluation: test_tree_active.cpp), N = 0 is a no-op, and
// internal cells that defer more sources than they keep in private memory give the same
// forces.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cstdio>

#include "gravity/fmm_solver.h"
#include "support/force_check.h"
#include "support/test_runtime.h"
#include "tree_bodies.h"
#include "units.h"

using namespace gcstream;

TEST_CASE("fmm subsets run only the nodes of the active particles", "[tree][fmm]") {
  auto rt = test::runtime();
  FmmSolver fmm(rt);
  const Particles p = test::king_in_subhalo(1000, 10000, 31);
  test::device_forces(fmm, p, units::G);
  const TreeStats full = fmm.last_stats();
  std::vector<std::uint32_t> gc(1000);
  for (std::uint32_t i = 0; i < 1000; ++i) gc[i] = i;
  test::device_forces(fmm, p, units::G, gc);
  const TreeStats part = fmm.last_stats();
  // Per target the work is that of the full evaluation (the same lists), for 1/11 of them.
  std::printf("fmm    GC subset: %zu of %zu targets, %.0f + %.1f interactions per target (full: %.0f + %.1f)\n",
              part.targets, full.targets, part.particle_interactions, part.cell_interactions,
              full.particle_interactions, full.cell_interactions);
  CHECK(full.targets == p.size());
  CHECK(part.targets == gc.size());
  CHECK(part.particle_interactions > 0);

  Particles none;
  CHECK(test::device_forces(fmm, none, units::G).empty());
}

TEST_CASE("fmm cells deferring more sources than their private list give bitwise the same forces", "[tree][fmm]") {
  // defer_cap 1: nearly every internal cell walks its sources a second time to write
  // its deferred list; the lists, and so every force, must be those of one walk.
  auto rt = test::runtime();
  const Particles p = test::king_in_subhalo(1000, 10000, 33);
  FmmConfig small;
  small.defer_cap = 1;
  FmmSolver one_walk(rt), two_walks(rt, small);
  const auto a = test::device_forces(one_walk, p, units::G);
  const auto b = test::device_forces(two_walks, p, units::G);
  REQUIRE(a.size() == b.size());
  CHECK(test::bitwise_differences(a, b) == 0);
  CHECK(one_walk.last_stats().cell_interactions == two_walks.last_stats().cell_interactions);
  small.defer_cap = 0;
  CHECK_THROWS_WITH(FmmSolver(rt, small), Catch::Matchers::Contains("defer cap"));
}

TEST_CASE("fmm walks whose pending-source lists overflow run again to bitwise the forces of one that fits",
          "[tree][fmm]") {
  // list_per_node 1: the first walk overflows its lists (and its children's counts come
  // up short), so it runs again with them grown until every level fits.
  auto rt = test::runtime();
  const Particles p = test::king_in_subhalo(1000, 10000, 35);
  FmmConfig tight, ample;
  tight.list_per_node = 1;
  ample.list_per_node = 1000;
  FmmSolver roomy(rt, ample), cramped(rt, tight);
  const auto a = test::device_forces(roomy, p, units::G);
  CHECK(roomy.last_walk_passes() == 1);
  const auto b = test::device_forces(cramped, p, units::G);
  std::printf("fmm with lists of 1 entry per node: %u walks\n", cramped.last_walk_passes());
  CHECK(cramped.last_walk_passes() >= 2);
  REQUIRE(a.size() == b.size());
  CHECK(test::bitwise_differences(a, b) == 0);
  CHECK(roomy.last_stats().cell_interactions == cramped.last_stats().cell_interactions);
  // A subset after a fresh overflow: the forces of its targets in the full evaluation.
  std::vector<std::uint32_t> gc(1000);
  for (std::uint32_t i = 0; i < gc.size(); ++i) gc[i] = i;
  FmmSolver cramped_subset(rt, tight);
  const auto c = test::device_forces(cramped_subset, p, units::G, gc);
  CHECK(cramped_subset.last_walk_passes() >= 2);
  CHECK(test::bitwise_differences(a, c, gc) == 0);
  tight.list_per_node = 0;
  CHECK_THROWS_WITH(FmmSolver(rt, tight), Catch::Matchers::Contains("list_per_node"));
}
