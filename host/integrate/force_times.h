#pragma once
#include <cstdint>

namespace gcstream {

// Wall seconds spent in the forces, each part waited for on the device: self-gravity
// over every particle, over active subsets (block steps), and the external field.
struct ForceTimes {
  double full = 0, subsets = 0, external = 0;
  std::uint64_t full_calls = 0, subset_calls = 0;

  ForceTimes since(const ForceTimes& start) const {
    return {full - start.full, subsets - start.subsets, external - start.external, full_calls - start.full_calls,
            subset_calls - start.subset_calls};
  }
};

}  // namespace gcstream
