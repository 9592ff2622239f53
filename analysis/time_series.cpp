#include "analysis/time_series.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gcstream::analysis {

LinearFit fit_line(const std::vector<double>& t, const std::vector<double>& y) {
  LinearFit f;
  double st = 0, sy = 0;
  std::vector<std::pair<double, double>> pts;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (std::isfinite(t[i]) && std::isfinite(y[i])) pts.emplace_back(t[i], y[i]), st += t[i], sy += y[i];
  f.n = pts.size();
  if (f.n < 2) return f;
  const double tm = st / f.n, ym = sy / f.n;
  double stt = 0, sty = 0;
  for (const auto& [ti, yi] : pts) stt += (ti - tm) * (ti - tm), sty += (ti - tm) * (yi - ym);
  if (!(stt > 0)) return f;
  f.slope = sty / stt;
  f.intercept = ym - f.slope * tm;
  f.mean = ym;
  if (f.n > 2) {
    double ss = 0;
    for (const auto& [ti, yi] : pts) ss += std::pow(yi - f.intercept - f.slope * ti, 2);
    f.slope_err = std::sqrt(ss / (f.n - 2) / stt);
  }
  f.percent_per_gyr = ym != 0 ? 100.0 * f.slope / ym : std::numeric_limits<double>::quiet_NaN();
  return f;
}

TimeSeries time_series(const std::vector<double>& time_gyr, const std::vector<StreamStatistics>& per_snapshot,
                       double from_gyr) {
  TimeSeries ts;
  ts.time_gyr = time_gyr;
  std::vector<double> t, w, lz, v;
  for (std::size_t k = 0; k < per_snapshot.size(); ++k) {
    const auto& s = per_snapshot[k];
    if (ts.segmentation.empty()) ts.segmentation = s.segmentation;
    ts.w_pc.push_back(s.w_pc), ts.sigma_lz.push_back(s.sigma_lz), ts.sigma_vlos.push_back(s.sigma_vlos);
    if (time_gyr[k] + 1e-9 < from_gyr || !s.valid()) continue;
    t.push_back(time_gyr[k]), w.push_back(s.w_pc.value), lz.push_back(s.sigma_lz.value), v.push_back(s.sigma_vlos.value);
  }
  ts.w_fit = fit_line(t, w);
  ts.sigma_lz_fit = fit_line(t, lz);
  ts.sigma_vlos_fit = fit_line(t, v);
  return ts;
}

}  // namespace gcstream::analysis
