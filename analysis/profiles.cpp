#include "analysis/profiles.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gcstream::analysis {

Histogram histogram(const std::vector<double>& values, double lo, double hi, double bin) {
  if (!(bin > 0) || !(hi > lo)) throw std::invalid_argument("histogram: needs bin > 0 and hi > lo");
  const std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((hi - lo) / bin - 1e-9)));
  Histogram h;
  h.edges.resize(n + 1);
  for (std::size_t k = 0; k <= n; ++k) h.edges[k] = lo + k * bin;
  h.counts.assign(n, 0.0);
  for (double v : values) {
    if (!(v >= lo) || !(v < h.edges[n])) continue;
    const auto k = std::min(n - 1, static_cast<std::size_t>((v - lo) / bin));
    h.counts[k] += 1, h.total += 1;
  }
  h.errors.resize(n);
  for (std::size_t k = 0; k < n; ++k) h.errors[k] = std::sqrt(h.counts[k]);
  return h;
}

Histogram transverse_profile(const std::vector<double>& dphi2_deg, double half_range_deg, double bin_deg) {
  return histogram(dphi2_deg, -half_range_deg, half_range_deg, bin_deg);
}

Histogram counts_along_stream(const std::vector<double>& phi1_deg, const std::vector<double>& dphi2_deg,
                              double bin_deg, double band_deg) {
  std::vector<double> in_band;
  for (std::size_t i = 0; i < phi1_deg.size(); ++i)
    if (std::fabs(dphi2_deg[i]) < band_deg) in_band.push_back(phi1_deg[i]);
  if (in_band.empty()) return histogram(in_band, -bin_deg, bin_deg, bin_deg);
  const auto [lo, hi] = std::minmax_element(in_band.begin(), in_band.end());
  const double start = std::floor(*lo / bin_deg) * bin_deg, end = (std::floor(*hi / bin_deg) + 1) * bin_deg;
  return histogram(in_band, start, end, bin_deg);
}

}  // namespace gcstream::analysis
