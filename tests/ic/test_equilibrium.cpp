// Sampled systems stay in equilibrium in isolation (direct-summation N-body).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "analysis/centre.h"
#include "analysis/energy.h"
#include "ic/dehnen_sphere.h"
#include "ic/softened_king.h"
#include "sim/direct_solver.h"
#include "sim/fixed_step.h"
#include "support/test_runtime.h"
#include "units.h"

using namespace gcstream;

namespace {

// Evolves p for `t_total` with steps dt and returns the worst relative change of the
// 10/50/90% Lagrangian radii (about the shrinking-sphere centre) seen at `checks` times.
struct Drift {
  double worst[3] = {0, 0, 0};
  double r0[3] = {0, 0, 0};
  double energy_error = 0;
};

Drift evolve(Particles p, double t_total, double dt, int checks) {
  auto rt = test::runtime();
  DirectSolver solver(rt);
  DeviceParticles dp(*rt, p);
  FixedStepIntegrator integ(rt, solver, dp, units::G);
  auto radii = [&] {
    dp.download(*rt, p);
    // A centre from many particles: the few hundred innermost ones wander by ~0.01 r0.
    return analysis::lagrangian_radii(p, analysis::shrinking_sphere_centre(p, 0.9, p.size() / 4), {0.1, 0.5, 0.9});
  };
  auto energy = [&] {
    integ.compute_forces();
    dp.download(*rt, p);
    const auto acc = integ.acc_pot().read(*rt);
    std::vector<double> phi(acc.size());
    for (std::size_t i = 0; i < acc.size(); ++i) phi[i] = acc[i].s[3];
    return analysis::energy_budget(p, phi).total();
  };
  Drift d;
  const auto start = radii();
  const double e0 = energy();
  for (int k = 0; k < 3; ++k) d.r0[k] = start[k];
  const long steps = std::lround(t_total / dt);
  for (int c = 1; c <= checks; ++c) {
    integ.advance(steps / checks, dt);
    const auto now = radii();
    for (int k = 0; k < 3; ++k) d.worst[k] = std::max(d.worst[k], std::fabs(now[k] / start[k] - 1));
    std::printf("  t/t_total=%.1f: r10/r50/r90 change %+.2f%% %+.2f%% %+.2f%%\n", double(c) / checks,
                100 * (now[0] / start[0] - 1), 100 * (now[1] / start[1] - 1), 100 * (now[2] / start[2] - 1));
  }
  d.energy_error = std::fabs(energy() / e0 - 1);
  return d;
}

}  // namespace

TEST_CASE("a 2e4-particle Dehnen gamma = 1 sphere keeps r50, r90 within 3% and r10 within 5% for 20 t_dyn", "[ic][equilibrium]") {
  ic::DehnenSphereParams params;  // SCu: 1e8 Msun, 0.75 kpc, 20 pc softening
  const auto s = ic::sample_dehnen_sphere(params, 2021, 20000);
  const double r_h = params.r0 / (std::sqrt(2.0) - 1);  // 2.414 r0
  const double t_dyn = std::sqrt(r_h * r_h * r_h / (units::G * 0.5 * params.mass));
  const double dt = 2.5e-3;
  const auto d = evolve(s.particles, 20 * t_dyn, dt, 10);
  std::printf("Dehnen gamma=1, N=2e4, eps=20 pc, 20 t_dyn (t_dyn = sqrt(r_h^3/(G M/2)) = %.1f Myr), dt = %.2f Myr: "
              "r10/r50/r90 = %.3f/%.3f/%.3f kpc, max change %.2f%%/%.2f%%/%.2f%%, |dE/E| = %.1e\n",
              t_dyn * units::time_unit_myr, dt * units::time_unit_myr, d.r0[0], d.r0[1], d.r0[2],
              100 * d.worst[0], 100 * d.worst[1], 100 * d.worst[2], d.energy_error);
  // Shot noise of a Lagrangian radius: the standard error of the q-quantile,
  // sqrt(q (1 - q) / N) / (dF/dln r), with F = (r/(r+r0))^2 for gamma = 1.
  for (int k = 0; k < 3; ++k) {
    const double q = k == 0 ? 0.1 : k == 1 ? 0.5 : 0.9, r = d.r0[k];
    const double noise = std::sqrt(q * (1 - q) / 20000.0) / (q * 2 * params.r0 / (r + params.r0));
    std::printf("  r%02.0f: max change %.2f%%, shot noise of the radius %.2f%%\n", 100 * q, 100 * d.worst[k], 100 * noise);
  }
  // r50 and r90 hold to 3%. r10 (17 softening lengths) moves by up to ~3 times its
  // 1.5% shot noise in some realisations (4.5% for this seed, 2.7% for seed 5), which
  // is two-body relaxation and phase mixing of the initial fluctuations with 5000 Msun
  // particles; it is held to 5%.
  CHECK(d.worst[0] < 0.05);
  CHECK(d.worst[1] < 0.03);
  CHECK(d.worst[2] < 0.03);
}

TEST_CASE("a 1e4-particle King GC keeps its Lagrangian radii within 3% for 20 t_dyn", "[ic][equilibrium]") {
  const ic::KingModel king;  // W0 = 2.5, r_t = 0.1 kpc, 5e4 Msun, 2 pc softening
  const Particles p = ic::sample_king_softened(king, 7);
  const double r_h = king.half_mass_radius();
  const double t_dyn = std::sqrt(r_h * r_h * r_h / (units::G * 0.5 * king.params().mass));
  const double dt = t_dyn / 40;
  const auto d = evolve(p, 20 * t_dyn, dt, 10);
  std::printf("King W0=2.5, N=1e4, eps=2 pc, 20 t_dyn (t_dyn = %.2f Myr), dt = %.3f Myr: r10/r50/r90 = %.4f/%.4f/%.4f kpc, "
              "max change %.2f%%/%.2f%%/%.2f%%, |dE/E| = %.1e\n",
              t_dyn * units::time_unit_myr, dt * units::time_unit_myr, d.r0[0], d.r0[1], d.r0[2], 100 * d.worst[0],
              100 * d.worst[1], 100 * d.worst[2], d.energy_error);
  for (double w : d.worst) CHECK(w < 0.03);
}
