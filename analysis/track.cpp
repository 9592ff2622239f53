#include "analysis/track.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gcstream::analysis {

double Track::operator()(double phi1_deg) const {
  const double x = (phi1_deg - centre) / scale;
  double y = 0;
  for (std::size_t j = coefficients.size(); j-- > 0;) y = y * x + coefficients[j];
  return y;
}

namespace {

// The track held at its end values outside its fitted range.
double held(const Track& t, double phi1) { return t(std::min(std::max(phi1, t.phi1_min), t.phi1_max)); }

}  // namespace

AlongStream::AlongStream(const Track& phi2, const Track& distance, double lo, double hi, double step) {
  lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);
  lo_ = lo, step_ = step;
  const std::size_t n = static_cast<std::size_t>(std::ceil((hi - lo) / step)) + 1;
  s_.assign(n + 1, 0.0);
  const double rad = 0.017453292519943295;
  for (std::size_t k = 1; k <= n; ++k) {
    const double a = lo + (k - 1) * step, b = a + step, m = 0.5 * (a + b);
    const double d = held(distance, m), dd = (held(distance, b) - held(distance, a)) / (step * rad);
    const double p2 = held(phi2, m) * rad, dp2 = (held(phi2, b) - held(phi2, a)) / step;
    const double ds = std::sqrt(d * d * (std::cos(p2) * std::cos(p2) + dp2 * dp2) + dd * dd) * step * rad;
    s_[k] = s_[k - 1] + ds;
  }
  const double zero = (*this)(0.0);
  for (auto& v : s_) v -= zero;
}

double AlongStream::operator()(double phi1) const {
  if (s_.empty()) return 0;
  const double u = (phi1 - lo_) / step_;
  if (u <= 0) return s_.front();
  const std::size_t k = static_cast<std::size_t>(u);
  if (k + 1 >= s_.size()) return s_.back();
  return s_[k] + (u - k) * (s_[k + 1] - s_[k]);
}

double robust_sigma(std::vector<double> v) {
  if (v.empty()) return 0;
  auto median = [](std::vector<double>& a) {
    auto mid = a.begin() + static_cast<std::ptrdiff_t>(a.size() / 2);
    std::nth_element(a.begin(), mid, a.end());
    return *mid;
  };
  const double m = median(v);
  for (auto& x : v) x = std::fabs(x - m);
  return 1.4826 * median(v);
}

Track fit_track(const std::vector<double>& phi1, const std::vector<double>& phi2, const Linalg& linalg,
                const TrackOptions& o) {
  const std::size_t n = phi1.size();
  const std::size_t need = std::max<std::size_t>(o.min_stars, static_cast<std::size_t>(o.degree) + 2);
  if (n < need)
    throw std::runtime_error("too few stars for a track: " + std::to_string(n) + " (need at least " +
                             std::to_string(need) + ")");
  Track t;
  const auto [lo, hi] = std::minmax_element(phi1.begin(), phi1.end());
  t.phi1_min = *lo, t.phi1_max = *hi;
  // x in [-1, 1] keeps the normal equations well conditioned (also in float on a device).
  t.centre = 0.5 * (t.phi1_min + t.phi1_max);
  t.scale = std::max(0.5 * (t.phi1_max - t.phi1_min), 1e-6);
  std::vector<double> x(n), w(n, 1.0), residual(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = (phi1[i] - t.centre) / t.scale;
  std::vector<double> a, b;
  for (t.iterations = 1; t.iterations <= o.max_iterations; ++t.iterations) {
    linalg.normal_equations(x, phi2, w, o.degree, a, b);
    t.coefficients = solve_spd(a, b);
    for (std::size_t i = 0; i < n; ++i) residual[i] = phi2[i] - t(phi1[i]);
    t.scatter_deg = robust_sigma(residual);
    const double limit = o.clip_sigma * t.scatter_deg;
    std::size_t changed = 0, kept = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double keep = std::fabs(residual[i]) <= limit ? 1.0 : 0.0;
      if (keep != w[i]) ++changed;
      w[i] = keep;
      kept += keep > 0;
    }
    t.n_used = kept;
    if (changed == 0 || kept < need) break;
  }
  t.iterations = std::min(t.iterations, o.max_iterations);
  return t;
}

}  // namespace gcstream::analysis
