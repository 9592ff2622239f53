#pragma once
#include <algorithm>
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

inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

}  // namespace gcstream::cli
