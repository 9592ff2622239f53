#pragma once
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

namespace gcstream::test {

// Rewrites 32-bit float bit patterns as a GPU that moves floats through flush-to-zero
// registers may: denormals become a zero of the same sign, every NaN becomes the
// canonical quiet NaN 0x7fc00000. Returns how many words changed.
std::size_t flush_float_bits(std::uint32_t* words, std::size_t count);

// What an FtzDriverEmulation saw and changed.
struct FtzDriverReport {
  std::size_t launches = 0;               // kernel launches while active
  std::size_t float_arguments = 0;        // float-typed buffer and scalar arguments of those launches
  std::size_t kernels_without_info = 0;   // launches whose argument types the runtime would not give
  // "kernel loaded|stored argument (type)" -> values rewritten: loads counted for const
  // buffers and scalars (others may hold stale memory), stores for non-const buffers.
  std::map<std::string, std::size_t> changed;
  std::string summary() const;
};

// While alive, every kernel launch in this process behaves as on a driver that flushes
// denormals and canonicalises NaNs: the __global buffers that the kernel declares as
// float or floatN are passed through flush_float_bits before it runs and again after it
// ran (its float loads and stores), and so are its float scalar arguments. The buffers
// are found from the kernel's declared argument types (clGetKernelArgInfo), never from
// knowing the solver, so any kernel that carries integers in float lanes is caught.
// It works by interposing clSetKernelArg, clCreateKernel and clEnqueueNDRangeKernel in
// the test executable (they forward to the real ones; inactive, nothing else changes).
// The kernels' programs must be compiled from source (GCSTREAM_CACHE_DIR=off while they
// are built): Intel's CPU runtime gives no argument types for a program loaded from a
// cached binary, and such launches are counted in kernels_without_info.
// One at a time; not thread-safe.
class FtzDriverEmulation {
 public:
  FtzDriverEmulation();
  ~FtzDriverEmulation();
  FtzDriverEmulation(const FtzDriverEmulation&) = delete;
  FtzDriverEmulation& operator=(const FtzDriverEmulation&) = delete;

  FtzDriverReport report() const;
};

}  // namespace gcstream::test
