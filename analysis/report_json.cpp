#include "analysis/report_json.h"

#include <cmath>

namespace gcstream::analysis {

nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

double number_or_nan(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : std::nan("");
}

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
