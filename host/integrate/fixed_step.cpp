#include "integrate/fixed_step.h"

namespace gcstream {

FixedStepIntegrator::FixedStepIntegrator(std::shared_ptr<cl::Runtime> rt, ForceSolver& solver,
                                         DeviceParticles& particles, double G, Vec3 reference,
                                         ExternalField* external)
    : rt_(rt), p_(particles), reference_(reference), all_(ActiveSet::everyone(*rt, particles.n)), leapfrog_(rt),
      forces_(*rt, solver, particles, G, external) {}

void FixedStepIntegrator::compute_forces() {
  forces_.compute(all_, reference_);
  forces_current_ = true;
}

void FixedStepIntegrator::advance(long steps, double dt) {
  if (steps <= 0) return;
  if (!forces_current_) compute_forces();
  const cl::DeviceArray<cl_double4>* ext = forces_.has_external() ? &forces_.external_acc() : nullptr;
  leapfrog_.kick(p_, all_, forces_.acc_pot(), 0.5 * dt, ext);
  for (long s = 0; s < steps; ++s) {
    leapfrog_.drift(p_, all_, dt);
    compute_forces();
    leapfrog_.kick(p_, all_, forces_.acc_pot(), s + 1 < steps ? dt : 0.5 * dt, ext);
  }
  rt_->finish();
}

}  // namespace gcstream
