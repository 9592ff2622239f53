#pragma once
#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace gcstream {

// std::sort's result for values whose order is total (no two equal unless identical, as
// (radius, index) pairs): halves sorted on two threads, then merged. Host analyses sort
// a large subhalo's million radii every diagnostics row.
template <class T>
void sort_on_two_threads(std::vector<T>& v) {
  if (v.size() < 100000 || std::thread::hardware_concurrency() < 2) return std::sort(v.begin(), v.end());
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::thread lower([&] { std::sort(v.begin(), mid); });
  std::sort(mid, v.end());
  lower.join();
  thread_local std::vector<T> merged;  // kept: a fresh million-element buffer costs page faults
  merged.resize(v.size());
  std::merge(v.begin(), mid, mid, v.end(), merged.begin());
  v.swap(merged);
}

}  // namespace gcstream
