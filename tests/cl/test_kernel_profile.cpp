// The per-device kernel table: defaults, the forced GPU profile, fitting to device limits,
// and solvers that build their variants without a failed compile on the way.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

#include "cl/kernel_profile.h"
#include "gravity/direct_solver.h"
#include "gravity/tree_solver.h"
#include "support/scoped_env.h"
#include "support/test_runtime.h"

using namespace gcstream;
namespace gcl = gcstream::cl;

namespace {

gcl::DeviceInfo fake_cpu(unsigned native_width, std::size_t max_group) {
  gcl::DeviceInfo d;
  d.platform = "Some OpenCL";
  d.name = "a CPU";
  d.is_cpu = true;
  d.native_float_width = native_width;
  d.preferred_float_width = native_width;
  d.max_work_group_size = max_group;
  return d;
}

}  // namespace

TEST_CASE("kernel table: CPUs get vectors of their native width, GPUs the GPU shapes", "[cl][profile]") {
  const auto avx512 = gcl::kernel_profile(fake_cpu(16, 4096), "auto");
  CHECK(avx512.entry == "cpu");
  CHECK(avx512.direct_variant == "vector");
  CHECK(avx512.direct_vector_width == 16);
  CHECK(avx512.tree_vector_width == 16);
  CHECK(avx512.tree_walk_group == 1);

  // An AVX2-only CPU: 8 lanes, not a 16-wide default that does not map onto its registers.
  const auto avx2 = gcl::kernel_profile(fake_cpu(8, 4096), "auto");
  CHECK(avx2.direct_vector_width == 8);
  CHECK(avx2.tree_vector_width == 8);

  auto gpu_device = fake_cpu(1, 1024);
  gpu_device.is_cpu = false;
  gpu_device.is_gpu = true;
  const auto gpu = gcl::kernel_profile(gpu_device, "auto");
  CHECK(gpu.entry == "gpu");
  CHECK(gpu.direct_variant == "tiled");
  CHECK(gpu.tree_vector_width == 8);
  CHECK(gpu.tree_walk_group == 64);
  CHECK(gpu.scan_group == 256);
  CHECK(gpu.sort_chunks == 1024);
  CHECK(gpu.host_field_vector_width == 1);
}

TEST_CASE("kernel table: GCSTREAM_KERNEL_PROFILE=gpu forces the GPU shapes on a CPU", "[cl][profile]") {
  const auto forced = gcl::kernel_profile(fake_cpu(16, 4096), "gpu");
  CHECK(forced.entry == "gpu");
  CHECK(forced.gpu_shapes);
  CHECK(forced.direct_variant == "tiled");
  CHECK(forced.direct_group == 128);
  CHECK(forced.tree_vector_width == 8);
  CHECK(forced.tree_walk_group == 64);
  CHECK(!forced.single_item_groups);
  CHECK(gcl::kernel_profile(fake_cpu(16, 4096), "cpu").entry == "cpu");
  CHECK_THROWS_WITH(gcl::kernel_profile(fake_cpu(16, 4096), "fast"),
                    Catch::Contains("GCSTREAM_KERNEL_PROFILE must be auto, cpu or gpu, not 'fast'"));
}

TEST_CASE("kernel table: group sizes never exceed the device's maximum", "[cl][profile]") {
  const auto small = gcl::kernel_profile(fake_cpu(16, 48), "gpu");
  CHECK(small.direct_group == 32);  // a power of two (compiled into the tiled kernel)
  CHECK(small.tree_walk_group <= 48);
  CHECK(small.scan_group <= 48);
  CHECK(small.host_field_group <= 48);
}

TEST_CASE("solvers build every vector width without a failed compile (no fallback by build error)",
          "[cl][profile]") {
  // A failed build leaves its log in the kernel cache; the x86 1/sqrt is chosen by the
  // preprocessor where the compiler has it, so no width may leave one.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("gcstream-profile-test-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  test::ScopedEnv cache_dir("GCSTREAM_CACHE_DIR", dir.c_str());
  auto rt = std::make_shared<gcl::Runtime>(test::runtime()->info());  // a fresh program cache
  for (unsigned vw : {4u, 8u, 16u}) {
    DirectKernelConfig d;
    d.variant = DirectKernelConfig::Variant::vector;
    d.vector_width = vw;
    TreeConfig t;
    t.vector_width = vw;
    CHECK_NOTHROW(DirectSolver(rt, d));
    if (vw != 8) CHECK_NOTHROW(TreeSolver(rt, t));  // 4: no estimate on any CPU; 16: none on AVX2
  }
  std::size_t logs = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind("build-", 0) == 0) ++logs;
  CHECK(logs == 0);
  fs::remove_all(dir);
}

TEST_CASE("an explicit x86 1/sqrt where the compiler has none is a clear error", "[cl][profile]") {
  auto rt = test::runtime();
  DirectKernelConfig d;
  d.variant = DirectKernelConfig::Variant::vector;
  d.vector_width = 4;  // no x86 estimate is written for 4 lanes
  d.rsqrt = "x86";
  CHECK_THROWS_WITH(DirectSolver(rt, d), Catch::Contains("has no x86 estimate at VW=4"));
}
