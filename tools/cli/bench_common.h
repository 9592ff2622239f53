#pragma once
#include <string>
#include <vector>

namespace gcstream::cli {

// Options shared by the `gcstream bench ...` programs.
struct BenchCommon {
  std::string device;
  std::string json;
  int repeats = 5;
  int warmup = 1;
};

}  // namespace gcstream::cli
