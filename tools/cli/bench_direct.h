#pragma once
#include <string>
#include <vector>

#include "cli/bench_common.h"

namespace gcstream::cli {

struct BenchDirectOptions {
  BenchCommon common;
  std::vector<std::size_t> sizes{16384, 65536, 131072};
  std::size_t cpu_targets = 512;  // targets timed in the single-threaded C++ loop
  std::string variant = "auto";
  unsigned vector_width = 0;
  unsigned work_group_size = 0;
  std::string rsqrt = "auto";
};

int run_bench_direct(const BenchDirectOptions& o);

}  // namespace gcstream::cli
