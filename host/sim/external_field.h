#pragma once
#include <string>

#include "cl/device_array.h"
#include "sim/device_particles.h"

namespace gcstream {

// A fixed external field evaluated on the device (the host galaxy): fills
// ext[i] = (a_x, a_y, a_z, Phi) at the galactocentric positions of the active
// particles. Every model uses the same contract (SWIFT's external-potential idea).
class ExternalField {
 public:
  virtual ~ExternalField() = default;
  virtual std::string name() const = 0;
  virtual void evaluate(const DeviceParticles& particles, const ActiveSet& active,
                        cl::DeviceArray<cl_double4>& ext) = 0;
};

}  // namespace gcstream
