#pragma once
// Single test-particle orbits in a static potential, in double precision: an adaptive
// Dormand-Prince 8(5,3) integrator (DOP853, Hairer, Norsett & Wanner) whose last step
// lands exactly on the requested end time.
#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include "potential/potential.h"
#include "util/vec3.h"

namespace gcstream::orbit {

struct PhaseSpace {
  Vec3 x;  // kpc
  Vec3 v;  // km/s
};

struct OrbitOptions {
  // Per-step error tolerance relative to |x| (position block) and |v| (velocity block):
  // the norms, not the components, so a component crossing zero does not force tiny steps.
  // Global errors scale with rtol: a Kepler ellipse (e = 0.5) at 1e-13 keeps |dE/E| at
  // 2.5e-11 over 100 orbits with ~80 steps per orbit (1e-12: 2.7e-10, 60 steps).
  double rtol = 1e-13;
  // Absolute floor added to both scales (kpc and km/s); 0 is fine unless the orbit
  // passes through x = 0 with v = 0.
  double atol = 0.0;
  double max_step = std::numeric_limits<double>::infinity();  // largest |step|, time units
  std::size_t max_steps = 1000000;  // attempted steps (accepted + rejected) before throwing
};

// Called at t = 0 and after every accepted step; t runs from 0 to duration (may be negative).
using Observer = std::function<void(double t, const PhaseSpace&)>;
// Same, but returning false stops the integration after that step.
using StepMonitor = std::function<bool(double t, const PhaseSpace&)>;

// The state after `duration` (time units kpc/(km/s); negative integrates backwards).
// Throws std::invalid_argument for bad options or a non-finite start, std::runtime_error
// when max_steps is exceeded or the step size underflows (e.g. at a singularity).
PhaseSpace integrate(const potential::Potential& pot, const PhaseSpace& start, double duration,
                     const OrbitOptions& opts = {}, const Observer& observer = {});

// As integrate, but `monitor` may stop early; *t_stop (if given) receives the time reached.
PhaseSpace integrate_until(const potential::Potential& pot, const PhaseSpace& start, double duration,
                           const StepMonitor& monitor, const OrbitOptions& opts = {},
                           double* t_stop = nullptr);

struct OrbitSample {
  double t;
  PhaseSpace w;
};

// n >= 1 samples at t_k = k * duration / (n - 1), k = 0..n-1 (n = 1: the start only), each
// hit exactly; the step size carries over between samples.
std::vector<OrbitSample> sample_orbit(const potential::Potential& pot, const PhaseSpace& start,
                                      double duration, std::size_t n, const OrbitOptions& opts = {});

// Specific energy v^2/2 + Phi and specific angular momentum x cross v.
double energy(const potential::Potential& pot, const PhaseSpace& w);
inline Vec3 angular_momentum(const PhaseSpace& w) { return cross(w.x, w.v); }

}  // namespace gcstream::orbit
