#include "cli/seed_point_json.h"

#include "cli/json_output.h"

namespace gcstream::cli {

nlohmann::json seed_point_json(const analysis::SeedPoint& p, bool with_point) {
  nlohmann::json j{{"n", p.summary.n},
                   {"runs", p.runs},
                   {"mean", finite_or_null(p.summary.mean)},
                   {"scatter", finite_or_null(p.summary.scatter)},
                   {"mean_err", finite_or_null(p.summary.mean_err)}};
  if (with_point) j["point"] = p.point;
  return j;
}

}  // namespace gcstream::cli
