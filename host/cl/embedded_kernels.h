#pragma once
#include <string>
#include <vector>

namespace gcstream::cl {

// A kernel file carried inside the binary (generated from kernels/*.cl at build time).
struct EmbeddedKernel {
  const char* name;    // file name, e.g. "direct_vector.cl"
  const char* source;  // its full text
};

const std::vector<EmbeddedKernel>& embedded_kernels();

// The source of one embedded file; throws if no such file was embedded.
const char* embedded_kernel_source(const std::string& name);

}  // namespace gcstream::cl
