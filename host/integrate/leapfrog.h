#pragma once
#include <memory>

#include "cl/runtime.h"
#include "particles/device_particles.h"

namespace gcstream {

// Device leapfrog updates on double state; the integrator composes them into KDK steps.
class Leapfrog {
 public:
  explicit Leapfrog(std::shared_ptr<cl::Runtime> runtime);

  // v += dt * (acc_pot.xyz + ext.xyz) for the active particles; ext may be null
  // (the hook through which the host galaxy's field enters).
  void kick(DeviceParticles& p, const ActiveSet& active, const cl::DeviceArray<cl_double4>& acc_pot, double dt,
            const cl::DeviceArray<cl_double4>* ext = nullptr);
  // x += dt * v for the active particles.
  void drift(DeviceParticles& p, const ActiveSet& active, double dt);

 private:
  std::shared_ptr<cl::Runtime> rt_;
  ::cl::Kernel kick_;
  ::cl::Kernel drift_;
  cl::DeviceArray<cl_double4> no_ext_;
};

}  // namespace gcstream
