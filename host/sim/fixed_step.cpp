#include "sim/fixed_step.h"

namespace gcstream {

FixedStepIntegrator::FixedStepIntegrator(std::shared_ptr<cl::Runtime> rt, ForceSolver& solver,
                                         DeviceParticles& particles, double G, Vec3 reference,
                                         ExternalField* external)
    : rt_(rt),
      solver_(solver),
      p_(particles),
      G_(G),
      reference_(reference),
      all_(ActiveSet::everyone(*rt, particles.n)),
      leapfrog_(rt),
      acc_pot_(*rt, particles.n, "accelerations and potentials"),
      external_(external),
      ext_(*rt, external ? particles.n : 1, "external-field accelerations") {}

void FixedStepIntegrator::compute_forces() {
  solver_.compute(p_, all_, reference_, G_, acc_pot_);
  if (external_) external_->evaluate(p_, all_, ext_);
  forces_current_ = true;
}

void FixedStepIntegrator::advance(long steps, double dt) {
  if (steps <= 0) return;
  if (!forces_current_) compute_forces();
  const cl::DeviceArray<cl_double4>* ext = external_ ? &ext_ : nullptr;
  leapfrog_.kick(p_, all_, acc_pot_, 0.5 * dt, ext);
  for (long s = 0; s < steps; ++s) {
    leapfrog_.drift(p_, all_, dt);
    compute_forces();
    leapfrog_.kick(p_, all_, acc_pot_, s + 1 < steps ? dt : 0.5 * dt, ext);
  }
  rt_->finish();
}

}  // namespace gcstream
