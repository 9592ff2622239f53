#pragma once
#include <cstdint>
#include <vector>

#include "cl/device_array.h"
#include "util/particles.h"

namespace gcstream {

// Particle state resident on the device: double positions and velocities (w unused),
// double masses, float softening lengths.
struct DeviceParticles {
  std::size_t n = 0;
  cl::DeviceArray<cl_double4> pos;
  cl::DeviceArray<cl_double4> vel;
  cl::DeviceArray<cl_double> mass;
  cl::DeviceArray<cl_float> softening;
  // Unique to each upload (never 0 after one): the solvers refit a tree only for the
  // upload it was built from, whose masses and softenings it keeps (kernels move
  // particles, they never change those).
  std::uint64_t upload_id = 0;

  DeviceParticles() = default;
  DeviceParticles(cl::Runtime& rt, const Particles& p);

  void upload(cl::Runtime& rt, const Particles& p);
  // Copies positions and velocities back (masses and softening do not change on the device).
  void download(cl::Runtime& rt, Particles& p) const;
};

// The particles a step works on: all of them, or an index list on the device.
struct ActiveSet {
  std::size_t count = 0;
  bool all = true;
  cl::DeviceArray<cl_uint> index;  // valid when !all

  static ActiveSet everyone(cl::Runtime& rt, std::size_t n);
  static ActiveSet subset(cl::Runtime& rt, const std::vector<std::uint32_t>& indices);
  // Makes this the given subset, reusing the device buffer when it is large enough.
  void assign(cl::Runtime& rt, const std::vector<std::uint32_t>& indices);
};

}  // namespace gcstream
