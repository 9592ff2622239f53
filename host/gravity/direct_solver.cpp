#include "gravity/direct_solver.h"

#include <algorithm>
#include <stdexcept>

#include "cl/error.h"
#include "cl/kernel_profile.h"
#include "util/round_up.h"

namespace gcstream {

DirectKernelConfig DirectKernelConfig::resolved(const cl::DeviceInfo& device) const {
  const auto table = cl::kernel_profile(device);
  DirectKernelConfig c = *this;
  if (c.variant == Variant::automatic) c.variant = table.direct_variant == "tiled" ? Variant::tiled : Variant::vector;
  if (c.vector_width == 0) c.vector_width = table.direct_vector_width;
  if (c.vector_width != 4 && c.vector_width != 8 && c.vector_width != 16)
    throw std::invalid_argument("direct kernel vector width must be 4, 8 or 16, not " +
                                std::to_string(c.vector_width));
  if (c.work_group_size == 0) c.work_group_size = table.direct_group;
  if (c.block == 0) c.block = table.direct_block;
  if (!cl::is_rsqrt_choice(c.rsqrt))
    throw std::invalid_argument("direct kernel rsqrt must be " + std::string(cl::rsqrt_choices) + ", not " + c.rsqrt);
  const bool vector_only = c.rsqrt == "x86" || c.rsqrt == "newton";
  if (c.variant == Variant::tiled && vector_only)
    throw std::invalid_argument("direct kernel rsqrt " + c.rsqrt + " needs the vector variant");
  if (c.rsqrt == "auto") c.rsqrt = table.rsqrt;
  // The table's choice is for its own variant; the tiled kernel has the plain ones.
  if (c.variant == Variant::tiled && (c.rsqrt == "auto" || c.rsqrt == "x86" || c.rsqrt == "newton")) c.rsqrt = "rsqrt";
  return c;
}

std::string DirectKernelConfig::describe() const {
  if (variant == Variant::vector)
    return "vector(VW=" + std::to_string(vector_width) + ", BLOCK=" + std::to_string(block) + ", " + rsqrt + ")";
  if (variant == Variant::tiled) return "tiled(WGS=" + std::to_string(work_group_size) + ", " + rsqrt + ")";
  return "automatic";
}

DirectSolver::DirectSolver(std::shared_ptr<cl::Runtime> runtime, DirectKernelConfig config)
    : rt_(std::move(runtime)), config_(config.resolved(rt_->info())) {
  if (!rt_->info().fp64)
    throw std::runtime_error("device " + rt_->info().name + " lacks cl_khr_fp64, which gcstream needs for particle state");
  build_kernels();
}

std::string DirectSolver::options(bool request_x86) const {
  const std::string o = cl::rsqrt_options(config_.rsqrt, request_x86);
  if (config_.variant == DirectKernelConfig::Variant::vector)
    return o + " -DVW=" + std::to_string(config_.vector_width) + " -DBLOCK=" + std::to_string(config_.block);
  return o + " -DWGS=" + std::to_string(config_.work_group_size);
}

void DirectSolver::build_program(bool request_x86) {
  const bool vector = config_.variant == DirectKernelConfig::Variant::vector;
  const std::string file = vector ? "direct_vector.cl" : "direct_tiled.cl";
  const char* kernel = vector ? "direct_vector" : "direct_tiled";
  std::vector<std::string> files{"common.cl", "sources.cl", file};
  if (vector) files.insert(files.begin() + 1, "vector_math.cl");
  const auto& program = rt_->program(files, options(request_x86));
  cl::checked("creating the direct-summation kernels", [&] {
    pack_ = ::cl::Kernel(program, "pack_sources");
    force_ = ::cl::Kernel(program, kernel);
  });
  if (request_x86 && !cl::compiled_x86_rsqrt(*rt_, program)) {
    if (config_.rsqrt == "x86")
      throw std::invalid_argument("direct kernel rsqrt x86: the compiler of " + rt_->info().name +
                                  " has no x86 estimate at VW=" + std::to_string(config_.vector_width));
    config_.rsqrt = "rsqrt";  // "auto": the portable 1/sqrt was compiled (same program)
  } else if (request_x86) {
    config_.rsqrt = "x86";
  }
}

void DirectSolver::build_kernels() {
  const bool vector = config_.variant == DirectKernelConfig::Variant::vector;
  build_program(vector && (config_.rsqrt == "auto" || config_.rsqrt == "x86"));
  if (vector) return;
  // The tiled group size is compiled in: fit it to what the built kernel can run.
  const std::size_t fits = cl::fit_work_group(force_, rt_->info(), config_.work_group_size);
  if (fits < config_.work_group_size) {
    std::size_t p = 1;
    while (p * 2 <= fits) p *= 2;
    config_.work_group_size = static_cast<unsigned>(p);
    build_program(false);
  }
}

void DirectSolver::ensure_capacity(std::size_t n) {
  if (src_.size() >= n) return;
  src_ = cl::DeviceArray<cl_float4>(*rt_, n, "direct-summation sources");
  src_half_eps_ = cl::DeviceArray<cl_float>(*rt_, n, "direct-summation softening");
}

void DirectSolver::compute(const DeviceParticles& p, const ActiveSet& active, const Vec3& reference, double G,
                           cl::DeviceArray<cl_double4>& acc_pot) {
  run(force_, p, active, reference, G, acc_pot);
}

void DirectSolver::compute_potentials(const DeviceParticles& p, const ActiveSet& active, const Vec3& reference,
                                      double G, cl::DeviceArray<cl_double4>& acc_pot) {
  if (config_.variant != DirectKernelConfig::Variant::vector) return compute(p, active, reference, G, acc_pot);
  if (!potential_()) {
    // The force kernel's options (its resolved 1/sqrt), so the potentials are its own.
    const auto& program = rt_->program({"common.cl", "vector_math.cl", "sources.cl", "direct_vector.cl"},
                                       options(config_.rsqrt == "x86") + " -DGC_POTENTIAL_ONLY");
    cl::checked("creating the direct potential kernel", [&] { potential_ = ::cl::Kernel(program, "direct_vector"); });
  }
  run(potential_, p, active, reference, G, acc_pot);
}

void DirectSolver::run(::cl::Kernel& kernel, const DeviceParticles& p, const ActiveSet& active, const Vec3& reference,
                       double G, cl::DeviceArray<cl_double4>& acc_pot) {
  if (p.n == 0 || active.count == 0) return;
  if (acc_pot.size() < p.n) throw std::logic_error("DirectSolver: acceleration buffer smaller than the particle set");
  ensure_capacity(p.n);
  const cl_uint n = static_cast<cl_uint>(p.n);
  const cl_uint n_targets = static_cast<cl_uint>(active.count);
  const cl_int use_index = active.all ? 0 : 1;
  cl::checked("running the direct-summation kernels", [&] {
    auto& q = rt_->queue();
    pack_.setArg(0, n);
    pack_.setArg(1, p.pos.buffer());
    pack_.setArg(2, p.mass.buffer());
    pack_.setArg(3, p.softening.buffer());
    pack_.setArg(4, cl_double4{{reference.x, reference.y, reference.z, 0.0}});
    pack_.setArg(5, G);
    pack_.setArg(6, src_.buffer());
    pack_.setArg(7, src_half_eps_.buffer());
    q.enqueueNDRangeKernel(pack_, ::cl::NullRange, ::cl::NDRange(round_up(n, 64)), ::cl::NullRange);

    kernel.setArg(0, n_targets);
    kernel.setArg(1, active.index.buffer());
    kernel.setArg(2, use_index);
    kernel.setArg(3, n);
    kernel.setArg(4, src_.buffer());
    kernel.setArg(5, src_half_eps_.buffer());
    kernel.setArg(6, acc_pot.buffer());
    if (config_.variant == DirectKernelConfig::Variant::vector) {
      // One work item per VW targets, one item per group: each group is one task for
      // PoCL's thread pool and there are no barriers to schedule.
      const std::size_t items = (n_targets + config_.vector_width - 1) / config_.vector_width;
      q.enqueueNDRangeKernel(kernel, ::cl::NullRange, ::cl::NDRange(items), ::cl::NDRange(1), nullptr, &last_force_);
    } else {
      const std::size_t wgs = config_.work_group_size;
      q.enqueueNDRangeKernel(kernel, ::cl::NullRange, ::cl::NDRange(round_up(n_targets, wgs)), ::cl::NDRange(wgs),
                             nullptr, &last_force_);
    }
  });
}

double DirectSolver::last_kernel_seconds() {
  return cl::checked("timing the direct-summation kernel", [&] {
    last_force_.wait();
    const auto start = last_force_.getProfilingInfo<CL_PROFILING_COMMAND_START>();
    const auto end = last_force_.getProfilingInfo<CL_PROFILING_COMMAND_END>();
    return static_cast<double>(end - start) * 1e-9;
  });
}

}  // namespace gcstream
