// The cell-cell solver on active subsets computes only the active particles (the
// bitwise equality with a full evaluation: test_tree_active.cpp), and N = 0 is a no-op.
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
