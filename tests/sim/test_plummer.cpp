// A Plummer sphere of 2000 particles integrated for 10 crossing times.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "analysis/energy.h"
#include "ic/plummer.h"
#include "gravity/direct_solver.h"
#include "integrate/fixed_step.h"
#include "support/test_runtime.h"
#include "units.h"

using namespace gcstream;
namespace gcl = gcstream::cl;

namespace {

analysis::Budget budget(gcl::Runtime& rt, FixedStepIntegrator& integ, const DeviceParticles& dp, Particles& p) {
  integ.compute_forces();
  dp.download(rt, p);
  const auto acc = integ.acc_pot().read(rt);
  std::vector<double> phi(acc.size());
  for (std::size_t i = 0; i < acc.size(); ++i) phi[i] = acc[i].s[3];
  return analysis::energy_budget(p, phi);
}

}  // namespace

TEST_CASE("Plummer sphere, N = 2000: |dE/E| < 1e-3 over 10 crossing times", "[sim][plummer]") {
  auto rt = test::runtime();
  const PlummerModel model{5e4, 0.01, 0.0005};
  Particles p = sample_plummer(model, 2000, units::G, 2024);
  const double t_cross =
      units::G * std::pow(model.mass, 2.5) / std::pow(2 * std::fabs(plummer_energy(model, units::G)), 1.5);
  const int steps_per_crossing = 128;
  DirectSolver solver(rt);
  DeviceParticles dp(*rt, p);
  FixedStepIntegrator integ(rt, solver, dp, units::G);
  const auto b0 = budget(*rt, integ, dp, p);
  CHECK(b0.virial_ratio() == Approx(1.0).margin(0.1));
  double worst = 0;
  for (int c = 0; c < 10; ++c) {
    integ.advance(steps_per_crossing, t_cross / steps_per_crossing);
    const auto b = budget(*rt, integ, dp, p);
    worst = std::max(worst, std::fabs(b.total() / b0.total() - 1));
  }
  std::printf("Plummer N=2000, 10 crossing times at t_cross/%d: max |dE/E| = %.2e, 2K/|W| at start %.3f\n",
              steps_per_crossing, worst, b0.virial_ratio());
  CHECK(worst < 1e-3);
}
