#pragma once
#include <string>

#include "cl/device_array.h"
#include "particles/device_particles.h"
#include "util/vec3.h"

namespace gcstream {
namespace io {
struct Checkpoint;
}

// What every self-gravity solver (direct, tree) provides: accelerations and potentials
// of the active particles due to all particles, written into acc_pot[i] = (ax, ay, az, Phi)
// at each active particle's own index; other entries are left untouched.
// `reference` is subtracted from positions before the float32 arithmetic.
class ForceSolver {
 public:
  virtual ~ForceSolver() = default;
  virtual std::string name() const = 0;
  virtual void compute(const DeviceParticles& particles, const ActiveSet& active, const Vec3& reference, double G,
                       cl::DeviceArray<cl_double4>& acc_pot) = 0;
  // The same potentials, bitwise, where only they are needed (the diagnostics'
  // unbinding); the acceleration entries are unspecified. A solver with no cheaper
  // path computes everything.
  virtual void compute_potentials(const DeviceParticles& particles, const ActiveSet& active, const Vec3& reference,
                                  double G, cl::DeviceArray<cl_double4>& acc_pot) {
    compute(particles, active, reference, G, acc_pot);
  }
  // What the next evaluation depends on besides the particles (a solver that keeps the
  // previous accelerations), so that a restart continues bitwise; none by default.
  virtual void dump(io::Checkpoint&) const {}
  // Takes back what dump wrote, before the restart's first evaluation; a checkpoint
  // without it (another solver, another opening criterion) starts the state afresh.
  virtual void restore(const io::Checkpoint&) {}
};

}  // namespace gcstream
