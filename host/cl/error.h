#pragma once
#include <stdexcept>
#include <string>

#include "cl/opencl.h"

namespace gcstream::cl {

// The symbolic name of an OpenCL status code ("CL_OUT_OF_RESOURCES", ...).
const char* error_name(cl_int code);

// Every OpenCL failure the engine reports: the call, its error name, and what it was doing.
class Error : public std::runtime_error {
 public:
  Error(cl_int code, const std::string& message);
  cl_int code() const { return code_; }

 private:
  cl_int code_;
};

// Converts a bindings exception into an Error that names the action, e.g.
// "OpenCL error CL_INVALID_KERNEL_ARGS in clEnqueueNDRangeKernel (direct force kernel)".
[[noreturn]] void rethrow(const ::cl::Error& e, const std::string& action);

// Runs f(); any OpenCL exception it throws becomes an Error naming `action`.
template <class F>
auto checked(const std::string& action, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const ::cl::Error& e) {
    rethrow(e, action);
  }
}

}  // namespace gcstream::cl
