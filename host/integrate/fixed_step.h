#pragma once
#include <memory>

#include "external/external_field.h"
#include "integrate/force_evaluation.h"
#include "gravity/force_solver.h"
#include "integrate/leapfrog.h"

namespace gcstream {

// Kick-drift-kick leapfrog with one global step for all particles: the mode tests
// and the isolated demo use (the block-step integrator builds on the same kernels).
// Consecutive half kicks are merged, so a step costs one force evaluation. An optional
// external field (the host galaxy) is added in every kick.
class FixedStepIntegrator {
 public:
  FixedStepIntegrator(std::shared_ptr<cl::Runtime> rt, ForceSolver& solver, DeviceParticles& particles, double G,
                      Vec3 reference = {}, ExternalField* external = nullptr);

  // Advances by `steps` steps of size dt (dt < 0 integrates backwards). State is
  // synchronised (positions and velocities at the same time) on return.
  void advance(long steps, double dt);

  // Forces at the current positions (acc_pot and external_acc hold them after the call).
  void compute_forces();
  const cl::DeviceArray<cl_double4>& acc_pot() const { return forces_.acc_pot(); }
  const cl::DeviceArray<cl_double4>& external_acc() const { return forces_.external_acc(); }
  void set_reference(const Vec3& r) { reference_ = r; }

 private:
  std::shared_ptr<cl::Runtime> rt_;
  DeviceParticles& p_;
  Vec3 reference_;
  ActiveSet all_;
  Leapfrog leapfrog_;
  ForceEvaluation forces_;
  bool forces_current_ = false;
};

}  // namespace gcstream
