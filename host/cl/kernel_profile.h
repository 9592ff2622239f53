#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "cl/device.h"
#include "cl/opencl.h"

namespace gcstream::cl {

// The launch parameters of every kernel family for one device, in one place (the idea
// of CLBlast's kernel database): a table of entries, each matching a kind of device
// or an OpenCL implementation, with defaults for CPUs and for GPUs. The solvers read
// their variants, vector widths and group sizes from here and nowhere else; user
// settings (DirectKernelConfig, TreeConfig) override single values.
//
// GCSTREAM_KERNEL_PROFILE=gpu forces the GPU entry on any device (so that CPUs run and
// test the GPU launch shapes); =cpu forces the CPU entry; unset or "auto" matches the
// device. Sizes are then fitted to the device: vector widths to its native float
// width, group sizes to CL_DEVICE_MAX_WORK_GROUP_SIZE (and, once a kernel is built,
// to its CL_KERNEL_WORK_GROUP_SIZE: fit_work_group).
struct KernelProfile {
  std::string entry;  // the table entry: "cpu", "gpu", "pocl-cpu", "intel-cpu"
  std::string why;    // how it was chosen ("device type CPU", "GCSTREAM_KERNEL_PROFILE=gpu", ...)
  bool gpu_shapes = false;

  // Direct summation: "vector" (VW targets per item, one item per group, no barriers)
  // or "tiled" (one target per item, sources staged in local memory by groups).
  std::string direct_variant = "vector";
  unsigned direct_vector_width = 16;
  unsigned direct_block = 1024;  // vector: sources per float32 partial sum
  unsigned direct_group = 128;   // tiled: work-group size

  // Tree walk: groups of tree_group_vectors x tree_vector_width targets share a walk;
  // tree_walk_group work items per work group (1: each item one task of a CPU pool).
  unsigned tree_vector_width = 16;
  unsigned tree_group_vectors = 2;
  unsigned tree_walk_group = 1;

  // FMM: source cells per float vector in its M2L (1: scalar, as GPUs want).
  unsigned fmm_lanes = 16;

  // Tree build: the exclusive scan runs in one group of scan_group items; the radix
  // sort over sort_chunks work items; single_item_groups launches the chunked kernels
  // (sort, bounding box) with one item per group (CPU tasks) instead of the driver's choice.
  unsigned scan_group = 1;
  unsigned sort_chunks = 16;
  bool single_item_groups = true;

  // Host field: particles per work item (explicit double vectors on CPUs) and group size.
  unsigned host_field_vector_width = 8;
  unsigned host_field_group = 64;

  // 1/sqrt in the force kernels: "auto" (the x86 estimate + Newton step where the
  // compiler offers it, else rsqrt), "rsqrt", "native_rsqrt", "newton" (native_rsqrt
  // + Newton step, vector kernels), "x86".
  std::string rsqrt = "auto";

  // One line per kernel family: which variant and sizes it gets.
  std::vector<std::pair<std::string, std::string>> describe() const;
};

// The entry for `device`, fitted to its limits. Throws std::invalid_argument for an
// unknown GCSTREAM_KERNEL_PROFILE value.
KernelProfile kernel_profile(const DeviceInfo& device);

// The same with the profile named explicitly ("auto", "cpu" or "gpu").
KernelProfile kernel_profile(const DeviceInfo& device, const std::string& forced);

// The largest work-group size not above `wanted` that `kernel` can run with on the
// device (CL_KERNEL_WORK_GROUP_SIZE), a multiple of its preferred multiple where that fits.
std::size_t fit_work_group(const ::cl::Kernel& kernel, const DeviceInfo& device, std::size_t wanted);

// The 1/sqrt choices of the force kernels (DirectKernelConfig::rsqrt, TreeConfig::rsqrt).
bool is_rsqrt_choice(const std::string& name);
extern const char* const rsqrt_choices;  // "auto, rsqrt, native_rsqrt, newton or x86"

// Build options for a force kernel's 1/sqrt; request_x86 asks for the x86 estimate
// where the compiler has it (vector kernels: see vector_math.cl).
std::string rsqrt_options(const std::string& rsqrt, bool request_x86);

class Runtime;
// Whether a program built with vector_math.cl and -DGC_X86_RSQRT compiled the x86
// estimate (true) or fell back to the portable 1/sqrt (runs its gc_rsqrt_path kernel).
bool compiled_x86_rsqrt(Runtime& rt, const ::cl::Program& program);

}  // namespace gcstream::cl
