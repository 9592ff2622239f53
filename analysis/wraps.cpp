#include "analysis/wraps.h"

#include <algorithm>
#include <cmath>

namespace gcstream::analysis {

WrapSelection select_main_wrap(const std::vector<double>& phi1, const std::vector<double>& distance,
                               const Linalg& linalg, const WrapOptions& o) {
  WrapSelection s;
  s.main.assign(phi1.size(), 1);
  TrackOptions to;
  to.degree = o.distance_degree;
  const std::size_t stride = o.max_track_stars > 0 ? (phi1.size() + o.max_track_stars - 1) / o.max_track_stars : 1;
  if (stride <= 1) {
    s.distance_track = fit_track(phi1, distance, linalg, to);
  } else {
    std::vector<double> p, d;
    for (std::size_t i = 0; i < phi1.size(); i += stride) p.push_back(phi1[i]), d.push_back(distance[i]);
    s.distance_track = fit_track(p, d, linalg, to);
  }
  if (!(o.window_sigma > 0)) return s;
  std::vector<double> r(phi1.size());
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = distance[i] - s.distance_track(phi1[i]);
  // Grows from the narrow core's scale to the RMS of everything within the window; it
  // stops where the window no longer takes in more stars.
  double sigma = robust_sigma(r);
  for (int it = 0; it < 100; ++it) {
    const double window = std::max(o.window_sigma * sigma, o.min_window_kpc);
    double ss = 0;
    std::size_t m = 0;
    for (double x : r)
      if (std::fabs(x) <= window) ss += x * x, ++m;
    const double next = m > 0 ? std::sqrt(ss / m) : sigma;
    const bool converged = std::fabs(next - sigma) <= 1e-9 * std::max(next, 1e-12);
    sigma = next;
    if (converged) break;
  }
  s.applied = true;
  s.depth_sigma_kpc = sigma;
  s.window_kpc = std::max(o.window_sigma * sigma, o.min_window_kpc);
  for (std::size_t i = 0; i < r.size(); ++i) {
    s.main[i] = std::fabs(r[i]) <= s.window_kpc;
    s.n_other += !s.main[i];
  }
  return s;
}

}  // namespace gcstream::analysis
