#include "util/quadrature.h"

#include <cmath>
#include <stdexcept>

namespace gcstream {

GaussLegendre::GaussLegendre(int n) : x(n), w(n) {
  if (n < 1) throw std::invalid_argument("Gauss-Legendre rule needs at least one node");
  for (int i = 0; i < (n + 1) / 2; ++i) {
    // Newton iteration on P_n from Tricomi's initial guess.
    double z = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p0 = 1, p1 = z;
      dp = n * (z * p1 - p0) / (z * z - 1);
      const double dz = p1 / dp;
      z -= dz;
      if (std::fabs(dz) < 1e-16) break;
    }
    x[i] = -z;
    x[n - 1 - i] = z;
    w[i] = w[n - 1 - i] = 2 / ((1 - z * z) * dp * dp);
  }
}

}  // namespace gcstream
