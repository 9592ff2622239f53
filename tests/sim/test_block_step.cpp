// Hierarchical block time steps against the fixed smallest step.
#include <catch2/catch.hpp>
#include <array>
#include <cmath>
#include <cstdio>

#include "analysis/energy.h"
#include "ic/plummer.h"
#include "sim/block_step.h"
#include "sim/direct_solver.h"
#include "sim/fixed_step.h"
#include "support/test_runtime.h"
#include "units.h"

using namespace gcstream;

namespace {

double energy_from(gcstream::cl::Runtime& rt, const DeviceParticles& dp, const gcstream::cl::DeviceArray<cl_double4>& acc) {
  Particles p;
  p.resize(dp.n);
  p.mass = dp.mass.read(rt);
  dp.download(rt, p);
  const auto a = acc.read(rt);
  std::vector<double> phi(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) phi[i] = a[i].s[3];
  return analysis::energy_budget(p, phi).total();
}

}  // namespace

TEST_CASE("block steps with the jerk criterion conserve a Plummer sphere's energy as well as the fixed smallest step, at lower cost",
          "[sim][block_step]") {
  auto rt = test::runtime();
  // A concentrated sphere with small softening: the central particles need ~10x
  // shorter steps than the outer ones.
  const PlummerModel model{5e4, 0.01, 0.0002};
  const Particles p0 = sample_plummer(model, 2000, units::G, 77);
  const double t_cross =
      units::G * std::pow(model.mass, 2.5) / std::pow(2 * std::fabs(plummer_energy(model, units::G)), 1.5);
  BlockStepConfig cfg;
  // dt_max resolves the core (t_core ~ t_cross / 3); finer levels serve close encounters.
  cfg.dt_max = t_cross / 64;
  cfg.max_level = 4;
  cfg.eta = 0.05;
  cfg.eta_jerk = 0.03;
  const long big_steps = std::lround(3 * t_cross / cfg.dt_max);  // 3 crossing times
  DirectSolver solver(rt);

  DeviceParticles dp(*rt, p0);
  BlockStepIntegrator block(rt, solver, dp, units::G, cfg);
  block.advance(1);
  const double e0 = energy_from(*rt, dp, block.acc_pot());
  double worst_block = 0;
  for (long s = 1; s < big_steps; s += 4) {
    block.advance(4);
    worst_block = std::max(worst_block, std::fabs(energy_from(*rt, dp, block.acc_pot()) / e0 - 1));
  }
  std::array<std::size_t, 7> occupancy{};
  for (auto l : block.levels()) ++occupancy[l];

  // The same run with every particle on the finest level's step.
  DeviceParticles fp(*rt, p0);
  FixedStepIntegrator fixed(rt, solver, fp, units::G);
  const long sub = 1L << cfg.max_level;
  const double dt_min = cfg.dt_max / sub;
  fixed.advance(sub, dt_min);
  fixed.compute_forces();
  const double f0 = energy_from(*rt, fp, fixed.acc_pot());
  double worst_fixed = 0;
  for (long s = 1; s < big_steps; s += 4) {
    fixed.advance(4 * sub, dt_min);
    fixed.compute_forces();
    worst_fixed = std::max(worst_fixed, std::fabs(energy_from(*rt, fp, fixed.acc_pot()) / f0 - 1));
  }
  const double fixed_cost = 2000.0 * sub * big_steps;
  const double block_cost = static_cast<double>(block.particle_force_evaluations());
  std::printf("Plummer N=2000, 3 t_cross: block steps (dt_max = t_cross/64, %u levels, eta = %.2f, eta_jerk = %.2f) max |dE/E| = %.2e "
              "with %.3g force evaluations; fixed dt_max/%ld: %.2e with %.3g (cost ratio %.2f); final levels 0-4: "
              "%zu %zu %zu %zu %zu\n",
              cfg.max_level, cfg.eta, cfg.eta_jerk, worst_block, block_cost, sub, worst_fixed, fixed_cost, block_cost / fixed_cost,
              occupancy[0], occupancy[1], occupancy[2], occupancy[3], occupancy[4]);
  // eps = 0.2 pc is ~1/6 of the core's interparticle spacing: encounters matter. The
  // acceleration criterion alone (eta_jerk = 0) misses them and the core (3.3e-4 here
  // against 2.6e-6); with the jerk term the block run lands within ~25% of the finest
  // fixed step (3.2e-6) at ~64% of its force evaluations.
  CHECK(worst_block < 1.5 * worst_fixed);
  CHECK(block_cost < 0.7 * fixed_cost);
  CHECK(block.time() == Approx((1 + 4 * ((big_steps - 1 + 3) / 4)) * cfg.dt_max));
}
