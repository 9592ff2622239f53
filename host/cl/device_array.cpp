#include "cl/device_array.h"

#include <cstdio>

namespace gcstream::cl {

void throw_allocation_failure(const Runtime& rt, std::size_t bytes, const std::string& what,
                              const std::string& detail) {
  char size[64];
  std::snprintf(size, sizeof size, "%.3g MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  throw Error(CL_MEM_OBJECT_ALLOCATION_FAILURE, "out of device memory: cannot allocate " + std::string(size) +
                                                    " for " + what + " on " + rt.info().name + " (" + detail + ")");
}

}  // namespace gcstream::cl
