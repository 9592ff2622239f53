#include "analysis/report_json.h"

#include <cmath>

namespace gcstream::analysis {

nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json seed_point_json(const SeedPoint& p, bool with_point) {
  nlohmann::json j{{"n", p.summary.n},
                   {"runs", p.runs},
                   {"mean", finite_or_null(p.summary.mean)},
                   {"scatter", finite_or_null(p.summary.scatter)},
                   {"mean_err", finite_or_null(p.summary.mean_err)}};
  if (with_point) j["point"] = p.point;
  return j;
}

}  // namespace gcstream::analysis
