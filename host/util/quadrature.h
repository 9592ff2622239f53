#pragma once
#include <vector>

namespace gcstream {

// Gauss-Legendre nodes and weights on [-1, 1] (n >= 1), accurate to double precision.
struct GaussLegendre {
  std::vector<double> x, w;
  explicit GaussLegendre(int n);
};

}  // namespace gcstream
