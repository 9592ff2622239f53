// Program builds: embedded sources, -D options, build failures and the binary cache.
#include <catch2/catch.hpp>
#include <map>
#include <utility>
#include <vector>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

#include "cl/embedded_kernels.h"
#include "cl/error.h"
#include "cl/program_builder.h"
#include "support/scoped_env.h"
#include "support/test_runtime.h"

using namespace gcstream;
namespace gcl = gcstream::cl;
namespace fs = std::filesystem;

TEST_CASE("every kernel file is embedded and builds on its own with default options", "[cl][program]") {
  auto rt = test::runtime();
  // The shared helpers (common.cl, vector_math.cl) are joined first, as the solvers do.
  const std::string common = gcl::embedded_kernel_source("common.cl");
  const std::string vector_math = gcl::embedded_kernel_source("vector_math.cl");
  // A file that builds on another one's functions is joined after it, as its solver does.
  const std::map<std::string, std::vector<std::string>> prerequisites = {
      {"fmm_walk.cl", {"tree_targets.cl", "fmm_expansion.cl"}}};
  for (const auto& k : gcl::embedded_kernels()) {
    const std::string name = k.name;
    if (name == "common.cl" || name == "vector_math.cl") continue;
    INFO(k.name);
    std::vector<std::pair<std::string, std::string>> sources = {{"common.cl", common}, {"vector_math.cl", vector_math}};
    if (auto it = prerequisites.find(name); it != prerequisites.end())
      for (const auto& before : it->second) sources.emplace_back(before, gcl::embedded_kernel_source(before));
    sources.emplace_back(k.name, k.source);
    CHECK_NOTHROW(gcl::build_program_from_sources(rt->context(), rt->info(), sources, ""));
  }
  CHECK_THROWS_WITH(gcl::embedded_kernel_source("missing.cl"), Catch::Contains("missing.cl"));
}

TEST_CASE("a failed build is one line naming the kernel file and the compiler error", "[cl][program]") {
  auto rt = test::runtime();
  const std::string bad = "__kernel void broken(__global float* x) {\n  x[0] = undeclared_symbol;\n}\n";
  try {
    gcl::build_program_from_sources(rt->context(), rt->info(), {{"broken_kernel.cl", bad}}, "");
    FAIL("the build should have failed");
  } catch (const gcl::Error& e) {
    const std::string msg = e.what();
    INFO(msg);
    CHECK(e.code() == CL_BUILD_PROGRAM_FAILURE);
    CHECK(msg.find("broken_kernel.cl") != std::string::npos);
    CHECK(msg.find("undeclared_symbol") != std::string::npos);
    CHECK(msg.find('\n') == std::string::npos);
    CHECK(msg.find("full build log") != std::string::npos);
  }
}

TEST_CASE("build options (-D) reach the kernel and compiled binaries are cached on disk", "[cl][program]") {
  auto rt = test::runtime();
  const fs::path dir = fs::temp_directory_path() / ("gcstream-cache-test-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  test::ScopedEnv cache_dir("GCSTREAM_CACHE_DIR", dir.c_str());
  const std::string src = "__kernel void fill(__global int* x) { x[get_global_id(0)] = VALUE; }\n";
  for (int round = 0; round < 2; ++round) {  // the second round loads the cached binary
    auto program = gcl::build_program_from_sources(rt->context(), rt->info(), {{"fill.cl", src}}, "-DVALUE=42");
    ::cl::Kernel k(program, "fill");
    ::cl::Buffer b(rt->context(), CL_MEM_READ_WRITE, 4 * sizeof(int));
    k.setArg(0, b);
    rt->queue().enqueueNDRangeKernel(k, ::cl::NullRange, ::cl::NDRange(4), ::cl::NullRange);
    int out[4] = {0, 0, 0, 0};
    rt->queue().enqueueReadBuffer(b, CL_TRUE, 0, sizeof out, out);
    CHECK(out[3] == 42);
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(dir)) files += entry.path().extension() == ".clbin";
    CHECK(files == 1);
  }
  fs::remove_all(dir);
}
