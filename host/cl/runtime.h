#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cl/device.h"
#include "cl/opencl.h"

namespace gcstream::cl {

// One device with its context, an in-order profiling queue and the programs built for it.
// Holds OpenCL objects through the C++ bindings, so everything is released on destruction.
class Runtime {
 public:
  explicit Runtime(const DeviceInfo& device);

  // Selects a device as select_device(spec) does and opens it.
  static std::shared_ptr<Runtime> open(const std::string& spec = "");

  const DeviceInfo& info() const { return info_; }
  const ::cl::Context& context() const { return context_; }
  ::cl::CommandQueue& queue() { return queue_; }

  // The program built from the embedded kernel files (concatenated in order, the
  // shared helpers first) with the given build options. Built once per process
  // and cached on disk per device (see program_cache.h).
  const ::cl::Program& program(const std::vector<std::string>& files, const std::string& options);

  // Blocks until all enqueued work is done.
  void finish();

 private:
  DeviceInfo info_;
  ::cl::Context context_;
  ::cl::CommandQueue queue_;
  std::map<std::string, ::cl::Program> programs_;
};

}  // namespace gcstream::cl
