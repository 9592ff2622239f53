#pragma once
#include <string>
#include <vector>

#include "cli/bench_common.h"

namespace gcstream::cli {

struct BenchHostFieldOptions {
  BenchCommon common;
  std::vector<std::size_t> sizes{100000, 1000000};
  std::string model;  // GalPot file; empty: DB98 model 1
};

int run_bench_host_field(const BenchHostFieldOptions& o);

}  // namespace gcstream::cli
