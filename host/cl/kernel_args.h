#pragma once
#include "cl/opencl.h"

namespace gcstream::cl {

// Sets a kernel's arguments 0, 1, 2, ... to args in order: one call per launch in
// place of a setArg line per index, so an argument list reads as the kernel's signature.
template <class... Args>
void set_args(::cl::Kernel& kernel, const Args&... args) {
  cl_uint index = 0;
  (kernel.setArg(index++, args), ...);
}

}  // namespace gcstream::cl
