#pragma once
#include <algorithm>
#include <vector>

namespace gcstream {

// The median of v (the mean of the two middle values for an even count; 0 when empty):
// the benchmarks' summary of repeated timings.
inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

}  // namespace gcstream
