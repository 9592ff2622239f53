#pragma once
// One grid point's seeds (analysis::SeedPoint) as JSON, the same record in
// suite collect's seed_scatter.json and population's seed_points.
#include <nlohmann/json.hpp>

#include "analysis/seed_scatter.h"

namespace gcstream::cli {

// {n, runs, mean, scatter, mean_err}, plus "point" when with_point.
nlohmann::json seed_point_json(const analysis::SeedPoint& p, bool with_point);

}  // namespace gcstream::cli
