#pragma once
#include <memory>
#include <string>

#include "cl/runtime.h"
#include "gravity/force_solver.h"

namespace gcstream {

// Tuning of the direct-summation kernels for one device. Zero / automatic values come
// from the device's entry in the kernel table (cl/kernel_profile.h); set ones override it.
struct DirectKernelConfig {
  enum class Variant { automatic, vector, tiled };
  Variant variant = Variant::automatic;
  unsigned vector_width = 0;      // vector variant: targets per work item (4, 8, 16)
  unsigned work_group_size = 0;   // tiled variant (fitted to the kernel's limit)
  unsigned block = 0;             // vector variant: sources per float32 partial sum
  // 1/sqrt: "auto" (the table's: the x86 estimate + Newton step where the compiler
  // has it, else rsqrt), "rsqrt", "native_rsqrt", "newton" (native_rsqrt + a Newton
  // step; vector variant) or "x86".
  std::string rsqrt = "auto";

  // The concrete choice for a device (resolves `automatic` and zero sizes).
  DirectKernelConfig resolved(const cl::DeviceInfo& device) const;
  std::string describe() const;
};

// Exact O(N^2) softened gravity on the device: the reference solver and the fast path
// for small N.
class DirectSolver final : public ForceSolver {
 public:
  explicit DirectSolver(std::shared_ptr<cl::Runtime> runtime, DirectKernelConfig config = {});

  std::string name() const override { return "direct"; }
  const DirectKernelConfig& config() const { return config_; }

  void compute(const DeviceParticles& particles, const ActiveSet& active, const Vec3& reference, double G,
               cl::DeviceArray<cl_double4>& acc_pot) override;
  // The vector variant sums potentials alone (GC_POTENTIAL_ONLY: ~0.6x the operations).
  void compute_potentials(const DeviceParticles& particles, const ActiveSet& active, const Vec3& reference, double G,
                          cl::DeviceArray<cl_double4>& acc_pot) override;

  // Device time of the last force kernel alone (seconds, from event profiling);
  // waits for it to finish.
  double last_kernel_seconds();

 private:
  void ensure_capacity(std::size_t n);
  void build_kernels();
  void build_program(bool request_x86);
  void run(::cl::Kernel& kernel, const DeviceParticles& p, const ActiveSet& active, const Vec3& reference, double G,
           cl::DeviceArray<cl_double4>& acc_pot);
  std::string options(bool request_x86) const;

  std::shared_ptr<cl::Runtime> rt_;
  DirectKernelConfig config_;
  ::cl::Kernel pack_;
  ::cl::Kernel force_;
  ::cl::Kernel potential_;  // built on first use
  cl::DeviceArray<cl_float4> src_;
  cl::DeviceArray<cl_float> src_half_eps_;
  ::cl::Event last_force_;
};

}  // namespace gcstream
