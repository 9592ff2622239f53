#include "cl/embedded_kernels.h"

#include <stdexcept>

namespace gcstream::cl {

const char* embedded_kernel_source(const std::string& name) {
  for (const auto& k : embedded_kernels())
    if (name == k.name) return k.source;
  throw std::runtime_error("no embedded kernel file named '" + name + "'");
}

}  // namespace gcstream::cl
