#include "cl/runtime.h"

#include "cl/error.h"
#include "cl/program_builder.h"

namespace gcstream::cl {

Runtime::Runtime(const DeviceInfo& device) : info_(device) {
  checked("creating a context on " + info_.name, [&] {
    context_ = ::cl::Context(info_.device);
    queue_ = ::cl::CommandQueue(context_, info_.device, CL_QUEUE_PROFILING_ENABLE);
  });
}

std::shared_ptr<Runtime> Runtime::open(const std::string& spec) {
  return std::make_shared<Runtime>(select_device(spec));
}

const ::cl::Program& Runtime::program(const std::vector<std::string>& files, const std::string& options) {
  std::string key = options;
  for (const auto& f : files) key += "|" + f;
  auto it = programs_.find(key);
  if (it == programs_.end()) it = programs_.emplace(key, build_program(context_, info_, files, options)).first;
  return it->second;
}

void Runtime::finish() {
  checked("waiting for the device queue", [&] { queue_.finish(); });
}

}  // namespace gcstream::cl
