// The flush-to-zero driver emulation (support/ftz_driver.h) itself: the bit rewrite,
// and that it reaches a kernel's float buffers and scalars found by their declared types.
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <vector>

#include "cl/device_array.h"
#include "cl/program_builder.h"
#include "support/ftz_driver.h"
#include "support/scoped_env.h"
#include "support/test_runtime.h"

using namespace gcstream;
namespace gcl = gcstream::cl;

namespace {
std::uint32_t bits(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}
}  // namespace

TEST_CASE("flush_float_bits zeroes denormals and canonicalises NaNs, leaving other floats", "[cl][ftz]") {
  // Denormals of both signs and small integers; normal floats, zeros and infinities;
  // the canonical NaN, a signalling NaN and a negative NaN with a payload.
  std::vector<std::uint32_t> w{5u,          0x80000007u, 0x007fffffu, bits(1.5f),  bits(-2e-38f), 0u,
                               0x80000000u, 0x7f800000u, 0xff800000u, 0x7fc00000u, 0x7f800001u,  0xffc12345u};
  const std::vector<std::uint32_t> expected{0u,          0x80000000u, 0u,          bits(1.5f),
                                            bits(-2e-38f), 0u,        0x80000000u, 0x7f800000u,
                                            0xff800000u, 0x7fc00000u, 0x7fc00000u, 0x7fc00000u};
  CHECK(test::flush_float_bits(w.data(), w.size()) == 5);
  CHECK(w == expected);
}

TEST_CASE("the FTZ driver emulation rewrites integers carried in a kernel's float arguments", "[cl][ftz]") {
  // A kernel that carries integers through float lanes, as the tree records once did:
  // on a flushing driver the small integers (denormal bit patterns) arrive as 0.
  auto rt = test::runtime();
  test::ScopedEnv no_cached_binaries("GCSTREAM_CACHE_DIR", "off");  // argument types: see ftz_driver.h
  const auto program = gcl::build_program_from_sources(
      rt->context(), rt->info(),
      {{"carry.cl", "__kernel void carry(__global const float2* f, const float s, __global const uint* u,\n"
                    "                    __global uint* out) {\n"
                    "  const uint i = get_global_id(0);\n"
                    "  out[3 * i] = as_uint(f[i].y); out[3 * i + 1] = u[i]; out[3 * i + 2] = as_uint(s);\n"
                    "}\n"}},
      "");
  ::cl::Kernel kernel(program, "carry");
  const std::size_t n = 64;
  std::vector<cl_float2> f(n);
  std::vector<cl_uint> u(n);
  for (std::size_t i = 0; i < n; ++i) {
    const cl_uint carried = static_cast<cl_uint>(i + 1);
    std::memcpy(&f[i].s[1], &carried, sizeof carried);
    f[i].s[0] = 1.0f;
    u[i] = carried;
  }
  gcl::DeviceArray<cl_float2> f_dev(*rt, n, "carried floats");
  gcl::DeviceArray<cl_uint> u_dev(*rt, n, "carried integers"), out(*rt, 3 * n, "carried out");
  const cl_uint scalar_int = 7;
  float scalar;
  std::memcpy(&scalar, &scalar_int, sizeof scalar);
  auto run = [&] {
    f_dev.write(*rt, f);
    u_dev.write(*rt, u);
    kernel.setArg(0, f_dev.buffer());
    kernel.setArg(1, scalar);
    kernel.setArg(2, u_dev.buffer());
    kernel.setArg(3, out.buffer());
    rt->queue().enqueueNDRangeKernel(kernel, ::cl::NullRange, ::cl::NDRange(n), ::cl::NullRange);
    return out.read(*rt);
  };
  const auto plain = run();
  test::FtzDriverReport report;
  std::vector<cl_uint> flushed;
  {
    test::FtzDriverEmulation ftz;
    flushed = run();
    report = ftz.report();
  }
  INFO(report.summary());
  CHECK(report.launches == 1);
  CHECK(report.kernels_without_info == 0);
  CHECK(report.float_arguments == 2);  // f and s; u and out are uint
  for (std::size_t i = 0; i < n; ++i) {
    CHECK(plain[3 * i] == i + 1);
    CHECK(flushed[3 * i] == 0);           // the float lane's integer is lost
    CHECK(flushed[3 * i + 1] == i + 1);   // the integer buffer is not touched
    CHECK(flushed[3 * i + 2] == 0);       // nor is the float scalar spared
    CHECK(plain[3 * i + 2] == scalar_int);
  }
  CHECK(report.changed.size() == 2);
  CHECK(run() == plain);  // inactive again: nothing is rewritten
}
