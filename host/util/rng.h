#pragma once
#include <cstdint>

namespace gcstream {

// A small, explicitly seeded generator (SplitMix64) whose output is fixed by the seed
// and stream alone, on every platform and standard library: sampling code derives one
// stream per particle or per component, so results do not depend on thread counts.
class Rng {
 public:
  explicit Rng(std::uint64_t seed, std::uint64_t stream = 0) : state_(mix(seed ^ mix(stream + 0x632be59bd9b4e019ull))) {}

  std::uint64_t next_u64() { return mix(state_ += 0x9e3779b97f4a7c15ull); }
  // Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  // Uniform in (0, 1], safe for logarithms.
  double uniform_open() { return 1.0 - uniform(); }

 private:
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
};

}  // namespace gcstream
