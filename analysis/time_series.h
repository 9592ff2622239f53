#pragma once
// The time evolution of (w, sigma_Lz, sigma_vlos) across a run's snapshots, with a
// straight-line fit to each (the paper's Appendix D: < 10% change per Gyr).
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "analysis/statistics.h"

namespace gcstream::analysis {

struct LinearFit {
  double slope = std::numeric_limits<double>::quiet_NaN();      // per Gyr
  double slope_err = std::numeric_limits<double>::quiet_NaN();  // from the residual scatter
  double intercept = std::numeric_limits<double>::quiet_NaN();  // at t = 0
  double mean = std::numeric_limits<double>::quiet_NaN();
  double percent_per_gyr = std::numeric_limits<double>::quiet_NaN();  // 100 slope / mean
  std::size_t n = 0;
};

// Unweighted least squares over the finite (t, y) pairs; NaN fields for fewer than 2.
// Unweighted because the per-snapshot "errors" are spreads over segments, not
// measurement errors, and would otherwise let the narrowest snapshot dominate.
LinearFit fit_line(const std::vector<double>& t_gyr, const std::vector<double>& y);

struct TimeSeries {
  std::string segmentation;
  std::vector<double> time_gyr;
  std::vector<Estimate> w_pc, sigma_lz, sigma_vlos;  // NaN where a snapshot had no statistics
  LinearFit w_fit, sigma_lz_fit, sigma_vlos_fit;
};

// `per_snapshot[k]` is the statistics of snapshot k for one segmentation; snapshots
// before `from_gyr` (e.g. before the stream formed) are listed but not fitted.
TimeSeries time_series(const std::vector<double>& time_gyr, const std::vector<StreamStatistics>& per_snapshot,
                       double from_gyr = 0.0);


}  // namespace gcstream::analysis
