#include "integrate/leapfrog.h"

#include "cl/error.h"
#include "util/round_up.h"

namespace gcstream {
namespace {
constexpr std::size_t kGroup = 64;
}

Leapfrog::Leapfrog(std::shared_ptr<cl::Runtime> runtime)
    : rt_(std::move(runtime)), no_ext_(*rt_, 1, "empty external field") {
  const auto& program = rt_->program({"common.cl", "leapfrog.cl"}, "");
  cl::checked("creating the leapfrog kernels", [&] {
    kick_ = ::cl::Kernel(program, "kick");
    drift_ = ::cl::Kernel(program, "drift");
  });
}

void Leapfrog::kick(DeviceParticles& p, const ActiveSet& active, const cl::DeviceArray<cl_double4>& acc_pot,
                    double dt, const cl::DeviceArray<cl_double4>* ext) {
  if (active.count == 0) return;
  cl::checked("running the kick kernel", [&] {
    kick_.setArg(0, static_cast<cl_uint>(active.count));
    kick_.setArg(1, active.index.buffer());
    kick_.setArg(2, static_cast<cl_int>(active.all ? 0 : 1));
    kick_.setArg(3, p.vel.buffer());
    kick_.setArg(4, acc_pot.buffer());
    kick_.setArg(5, ext ? ext->buffer() : no_ext_.buffer());
    kick_.setArg(6, static_cast<cl_int>(ext ? 1 : 0));
    kick_.setArg(7, dt);
    rt_->queue().enqueueNDRangeKernel(kick_, ::cl::NullRange, ::cl::NDRange(round_up(active.count, kGroup)),
                                      ::cl::NullRange);
  });
}

void Leapfrog::drift(DeviceParticles& p, const ActiveSet& active, double dt) {
  if (active.count == 0) return;
  cl::checked("running the drift kernel", [&] {
    drift_.setArg(0, static_cast<cl_uint>(active.count));
    drift_.setArg(1, active.index.buffer());
    drift_.setArg(2, static_cast<cl_int>(active.all ? 0 : 1));
    drift_.setArg(3, p.pos.buffer());
    drift_.setArg(4, p.vel.buffer());
    drift_.setArg(5, dt);
    rt_->queue().enqueueNDRangeKernel(drift_, ::cl::NullRange, ::cl::NDRange(round_up(active.count, kGroup)),
                                      ::cl::NullRange);
  });
}

}  // namespace gcstream
