// The tree solver inside the block-step integrator: energy of a GC in a subhalo.
#include <catch2/catch.hpp>
#include <array>
#include <cmath>
#include <cstdio>

#include "analysis/energy.h"
#include "integrate/block_step.h"
#include "gravity/direct_solver.h"
#include "gravity/tree_solver.h"
#include "support/test_runtime.h"
#include "tree_bodies.h"
#include "units.h"

using namespace gcstream;

TEST_CASE("block steps with tree forces conserve a GC-in-subhalo's energy over 300 steps",
          "[tree][block_step]") {
  auto rt = test::runtime();
  // 500 stars (2 pc softening) 0.5 kpc from the centre of a 1e8 Msun Dehnen subhalo of
  // 5000 particles (20 pc): 300 steps of 1 Myr on up to 3 levels, so that most
  // evaluations are of active subsets (the tree refits) and some of everyone (it rebuilds).
  const Particles p0 = test::king_in_subhalo(500, 5000, 21);
  BlockStepConfig cfg;
  cfg.dt_max = 1.0 / units::time_unit_myr;
  cfg.max_level = 3;
  cfg.eta = 0.1;
  const long steps = 300, every = 30;
  DirectSolver exact(rt);
  gcstream::cl::DeviceArray<cl_double4> acc(*rt, p0.size(), "energy forces");
  // The energy with exact (direct-summation) potentials, so the tree's own potential
  // error does not enter the measure.
  auto energy = [&](const DeviceParticles& dp) {
    exact.compute(dp, ActiveSet::everyone(*rt, dp.n), {}, units::G, acc);
    Particles p = p0;
    dp.download(*rt, p);
    const auto a = acc.read(*rt);
    std::vector<double> phi(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) phi[i] = a[i].s[3];
    return analysis::energy_budget(p, phi).total();
  };
  TreeSolver tree(rt);
  DeviceParticles dp(*rt, p0);
  BlockStepIntegrator integ(rt, tree, dp, units::G, cfg);
  integ.prepare();
  const double e0 = energy(dp);
  double worst = 0, last = 0;
  std::array<std::size_t, 4> occupancy{};
  for (long s = 0; s < steps; s += every) {
    integ.advance(every);
    last = energy(dp) / e0 - 1;
    worst = std::max(worst, std::fabs(last));
    for (auto l : integ.levels()) ++occupancy[l];
  }
  const double substeps = static_cast<double>(integ.substeps()) / steps;
  std::printf("GC 500 in subhalo 5000, 300 x 1 Myr block steps with the tree (theta %.2f): max |dE/E| %.2e (%.2e at "
              "the end); %.1f substeps per step; levels 0-3 at sync points: %zu %zu %zu %zu\n",
              tree.config().theta, worst, last, substeps, occupancy[0], occupancy[1], occupancy[2], occupancy[3]);
  CHECK(substeps > 1.5);  // substeps of active subsets happened
  // Tree forces are not exact gradients (median error ~5e-4 at theta 0.9), so energy is
  // kept less well than with direct forces (2e-6 with eta 0.05 on 4 levels), but it must
  // not run away.
  CHECK(worst < 1e-4);
}
