#include <catch2/catch.hpp>
#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "util/parallel_sort.h"

using namespace gcstream;

TEST_CASE("the two-thread sort gives std::sort's order, ties in radius included", "[analysis][sort]") {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> shell(0, 999);  // many equal radii: the index breaks each tie
  for (std::size_t n : {std::size_t{10}, std::size_t{99999}, std::size_t{100000}, std::size_t{250001}}) {
    std::vector<std::pair<double, std::size_t>> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = {0.01 * shell(rng), n - i};
    std::shuffle(v.begin(), v.end(), rng);
    auto ref = v;
    std::sort(ref.begin(), ref.end());
    sort_on_two_threads(v);
    CHECK(v == ref);
  }
}
