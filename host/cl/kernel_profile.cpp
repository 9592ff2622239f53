#include "cl/kernel_profile.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <stdexcept>

#include "cl/device_array.h"
#include "cl/error.h"
#include "cl/runtime.h"

namespace gcstream::cl {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool contains(const std::string& haystack, const char* needle) { return lower(haystack).find(needle) != std::string::npos; }

// The CPU default (what PoCL runs fastest, measured on AVX-512 and AVX2 machines):
// explicit float vectors over targets, one item per work group, no barriers.
KernelProfile cpu_entry() {
  KernelProfile p;
  p.entry = "cpu";
  return p;
}

// The GPU default: one target per item in groups that share local memory (direct),
// groups of 64 walkers, a multi-item scan and many sort chunks, scalar host field.
KernelProfile gpu_entry() {
  KernelProfile p;
  p.entry = "gpu";
  p.gpu_shapes = true;
  p.direct_variant = "tiled";
  p.direct_group = 128;
  p.tree_vector_width = 8;
  p.tree_group_vectors = 2;
  p.tree_walk_group = 64;
  p.fmm_lanes = 1;
  p.scan_group = 256;
  p.sort_chunks = 1024;
  p.single_item_groups = false;
  p.host_field_vector_width = 1;
  p.host_field_group = 64;
  p.rsqrt = "rsqrt";
  return p;
}

// Entries for particular implementations, applied over the CPU or GPU default of their
// device type (first match wins). Add a device here when measurements show it runs a
// different choice faster; `gcstream devices --kernels` shows the result.
struct Entry {
  const char* name;
  bool (*matches)(const DeviceInfo&);
  void (*apply)(KernelProfile&);
};

const Entry implementation_entries[] = {
    {"pocl-cpu", [](const DeviceInfo& d) { return d.is_cpu && contains(d.platform, "portable computing language"); },
     [](KernelProfile&) {}},
    // Intel's CPU runtime has no x86 builtins in OpenCL C, and its rsqrt() is slow;
    // native_rsqrt is the bare hardware estimate (1e-4 errors: tests/kernels fail with
    // it), so it gets the Newton step: 1.7x faster than rsqrt() at float precision.
    {"intel-cpu", [](const DeviceInfo& d) { return d.is_cpu && contains(d.platform, "intel(r) opencl"); },
     [](KernelProfile& p) { p.rsqrt = "newton"; }},
};

unsigned floor_pow2(unsigned v) {
  unsigned p = 1;
  while (p * 2 <= v) p *= 2;
  return p;
}

// Vector widths of the CPU entries follow the device's native float width (16 with
// AVX-512, 8 with AVX2), within the 4..16 the kernels are written for.
unsigned native_lanes(const DeviceInfo& d) {
  const unsigned native = d.native_float_width > 0 ? d.native_float_width : d.preferred_float_width;
  return std::clamp(floor_pow2(std::max(1u, native)), 4u, 16u);
}

void fit_to_device(KernelProfile& p, const DeviceInfo& d) {
  if (!p.gpu_shapes) {
    p.direct_vector_width = std::min(p.direct_vector_width, native_lanes(d));
    p.tree_vector_width = std::min(p.tree_vector_width, native_lanes(d));
    p.fmm_lanes = std::min(p.fmm_lanes, native_lanes(d));
  }
  const auto cap = [&](unsigned& g) {
    g = static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(g, d.max_work_group_size)));
  };
  cap(p.direct_group);
  cap(p.tree_walk_group);
  cap(p.scan_group);
  cap(p.host_field_group);
  // The tiled kernel's group size is compiled in (reqd_work_group_size): a power of two.
  p.direct_group = floor_pow2(p.direct_group);
}

}  // namespace

KernelProfile kernel_profile(const DeviceInfo& device, const std::string& forced) {
  KernelProfile p;
  if (forced == "gpu") {
    p = gpu_entry();
    p.why = "GCSTREAM_KERNEL_PROFILE=gpu";
  } else if (forced == "cpu") {
    p = cpu_entry();
    p.why = "GCSTREAM_KERNEL_PROFILE=cpu";
  } else if (forced.empty() || forced == "auto") {
    p = device.is_cpu ? cpu_entry() : gpu_entry();
    p.why = device.is_cpu ? "device type CPU" : "device type not CPU";
    for (const auto& e : implementation_entries)
      if (e.matches(device)) {
        e.apply(p);
        p.entry = e.name;
        p.why += ", implementation entry";
        break;
      }
  } else {
    throw std::invalid_argument("GCSTREAM_KERNEL_PROFILE must be auto, cpu or gpu, not '" + forced + "'");
  }
  fit_to_device(p, device);
  return p;
}

KernelProfile kernel_profile(const DeviceInfo& device) {
  const char* env = std::getenv("GCSTREAM_KERNEL_PROFILE");
  return kernel_profile(device, env ? env : "");
}

std::vector<std::pair<std::string, std::string>> KernelProfile::describe() const {
  const auto s = [](unsigned v) { return std::to_string(v); };
  std::vector<std::pair<std::string, std::string>> out;
  if (direct_variant == "tiled")
    out.emplace_back("direct", "tiled, one target per item, groups of " + s(direct_group) + ", " + rsqrt);
  else
    out.emplace_back("direct", "vector, " + s(direct_vector_width) + " targets per item, blocks of " +
                                   s(direct_block) + ", " + rsqrt);
  out.emplace_back("tree walk", s(tree_group_vectors) + " x " + s(tree_vector_width) + " targets per item, " +
                                    (tree_walk_group == 1 ? std::string("one item per group")
                                                          : "groups of " + s(tree_walk_group)) +
                                    ", " + rsqrt);
  out.emplace_back("fmm", fmm_lanes == 1 ? std::string("scalar float M2L")
                                         : "float" + s(fmm_lanes) + " M2L lanes");
  out.emplace_back("tree scan", scan_group == 1 ? std::string("single item") : s(scan_group) + " items in one group");
  out.emplace_back("radix sort", s(sort_chunks) + " chunks, " +
                                     (single_item_groups ? "one item per group" : "driver-chosen groups"));
  out.emplace_back("host field", (host_field_vector_width == 1 ? std::string("scalar")
                                                               : "double" + s(host_field_vector_width) + " lanes") +
                                     ", groups of " + s(host_field_group));
  return out;
}

std::size_t fit_work_group(const ::cl::Kernel& kernel, const DeviceInfo& device, std::size_t wanted) {
  std::size_t max = 0, multiple = 1;
  checked("querying a kernel's work-group limits", [&] {
    max = kernel.getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(device.device);
    multiple = kernel.getWorkGroupInfo<CL_KERNEL_PREFERRED_WORK_GROUP_SIZE_MULTIPLE>(device.device);
  });
  max = std::min(max, device.max_work_group_size);
  if (wanted <= max) return std::max<std::size_t>(1, wanted);
  if (multiple > 1 && max >= multiple) return max / multiple * multiple;
  return std::max<std::size_t>(1, max);
}

const char* const rsqrt_choices = "auto, rsqrt, native_rsqrt, newton or x86";

bool is_rsqrt_choice(const std::string& n) {
  return n == "auto" || n == "rsqrt" || n == "native_rsqrt" || n == "newton" || n == "x86";
}

std::string rsqrt_options(const std::string& rsqrt, bool request_x86) {
  std::string o = "-DGC_RSQRT=" + std::string(rsqrt == "native_rsqrt" ? "native_rsqrt" : "rsqrt");
  if (rsqrt == "newton") o += " -DGC_RSQRT_NEWTON";
  if (request_x86) o += " -DGC_X86_RSQRT";
  return o;
}

bool compiled_x86_rsqrt(Runtime& rt, const ::cl::Program& program) {
  DeviceArray<cl_int> path(rt, 1, "1/sqrt probe");
  checked("probing the compiled 1/sqrt", [&] {
    ::cl::Kernel probe(program, "gc_rsqrt_path");
    probe.setArg(0, path.buffer());
    rt.queue().enqueueNDRangeKernel(probe, ::cl::NullRange, ::cl::NDRange(1), ::cl::NDRange(1));
  });
  cl_int v = 0;
  path.read(rt, &v, 1);
  return v == 1;
}

}  // namespace gcstream::cl
