#pragma once
#include <memory>

#include "cl/device_array.h"
#include "cl/runtime.h"
#include "particles/device_particles.h"
#include "external/external_field.h"
#include "gravity/force_solver.h"
#include "integrate/force_times.h"
#include "util/vec3.h"

namespace gcstream {

// The forces both integrators kick with: self-gravity from a ForceSolver plus an
// optional external field (the host galaxy), for a set of active particles, into
// acc_pot[i] = (a, Phi_self) and external_acc[i] = (a, Phi_ext). Without a field the
// external accelerations stay zero, so the kicks add nothing.
class ForceEvaluation {
 public:
  ForceEvaluation(cl::Runtime& rt, ForceSolver& solver, DeviceParticles& particles, double G,
                  ExternalField* external);

  // `reference` is the float32 reference point of the self-gravity arithmetic.
  void compute(const ActiveSet& active, const Vec3& reference);

  const cl::DeviceArray<cl_double4>& acc_pot() const { return acc_pot_; }
  const cl::DeviceArray<cl_double4>& external_acc() const { return ext_; }
  cl::DeviceArray<cl_double4>& acc_pot() { return acc_pot_; }
  cl::DeviceArray<cl_double4>& external_acc() { return ext_; }
  bool has_external() const { return external_ != nullptr; }
  ExternalField* external() const { return external_; }
  // Active particles summed over every compute() call.
  std::uint64_t evaluations() const { return evaluations_; }
  // Wall time of every compute() call, split by what it computed.
  const ForceTimes& times() const { return times_; }

 private:
  cl::Runtime& rt_;
  ForceSolver& solver_;
  DeviceParticles& p_;
  double G_;
  ExternalField* external_;
  cl::DeviceArray<cl_double4> acc_pot_, ext_;
  std::uint64_t evaluations_ = 0;
  ForceTimes times_;
};

}  // namespace gcstream
