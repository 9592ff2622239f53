// A two-body Kepler orbit integrated with the device kernels (direct forces + leapfrog).
#include <catch2/catch.hpp>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include "gravity/direct_solver.h"
#include "integrate/fixed_step.h"
#include "support/test_runtime.h"

using namespace gcstream;
namespace gcl = gcstream::cl;

namespace {

constexpr double G = 1.0;  // the solvers take G as given

// Exact energy of two point masses, in double on the host.
double two_body_energy(const Particles& p) {
  const double k = 0.5 * p.mass[0] * dot(p.vel[0], p.vel[0]) + 0.5 * p.mass[1] * dot(p.vel[1], p.vel[1]);
  return k - G * p.mass[0] * p.mass[1] / norm(p.pos[1] - p.pos[0]);
}

// Masses m1, m2 on an orbit of semi-major axis 1 and eccentricity e, started at apocentre,
// centre of mass at rest at the origin.
Particles kepler_pair(double m1, double m2, double e) {
  const double M = m1 + m2, a = 1.0;
  const double r_apo = a * (1 + e);
  const double v_apo = std::sqrt(G * M / a * (1 - e) / (1 + e));
  Particles p;
  p.push_back({-m2 / M * r_apo, 0, 0}, {0, -m2 / M * v_apo, 0}, m1, 0.0);
  p.push_back({m1 / M * r_apo, 0, 0}, {0, m1 / M * v_apo, 0}, m2, 0.0);
  return p;
}

}  // namespace

TEST_CASE("Kepler orbit: energy conserved to < 1e-6 over 100 orbits, and reversal returns to the start",
          "[sim][kepler]") {
  auto rt = test::runtime();
  DirectSolver solver(rt);
  const double e = 0.5;
  Particles p = kepler_pair(1.0, 0.5, e);
  const Particles start = p;
  const double period = 2 * M_PI / std::sqrt(G * 1.5);
  const long steps_per_orbit = 2000, orbits = 100;
  const double dt = period / steps_per_orbit;

  DeviceParticles dp(*rt, p);
  FixedStepIntegrator integ(rt, solver, dp, G);
  const double e0 = two_body_energy(p);
  double worst = 0;
  for (long k = 0; k < orbits; ++k) {
    integ.advance(steps_per_orbit, dt);
    dp.download(*rt, p);
    worst = std::max(worst, std::fabs(two_body_energy(p) / e0 - 1));
  }
  const double separation_after = norm(p.pos[1] - p.pos[0]);
  integ.advance(steps_per_orbit * orbits, -dt);
  dp.download(*rt, p);
  double back = 0;
  for (int i = 0; i < 2; ++i) back = std::max({back, norm(p.pos[i] - start.pos[i]), norm(p.vel[i] - start.vel[i])});
  std::printf("Kepler e=%.1f, %ld steps/orbit, %ld orbits: max |dE/E| = %.2e, separation after = %.6f (apo %.1f); "
              "reversed: max |dx|,|dv| from start = %.2e\n",
              e, steps_per_orbit, orbits, worst, separation_after, 1 + e, back);
  CHECK(worst < 1e-6);
  // Reversal undoes the dynamics exactly, not float32 rounding: each of the 2 x 2e5 steps
  // rounds positions and velocities by ~FLT_EPSILON, a random walk of sqrt(steps) of them
  // (2.7e-5 measured on an AMD EPYC, below 1e-5 on a Xeon): the bound is 4x that walk.
  const double rounding_walk = std::sqrt(2.0 * steps_per_orbit * orbits) * FLT_EPSILON;
  CHECK(back < 4 * rounding_walk);
}
