#pragma once
// Shared pieces of the JSON records the reports write (analyze, population, classify,
// a suite's results): numbers that may be NaN, and one grid point's seeds.
#include <nlohmann/json.hpp>

#include "analysis/seed_scatter.h"

namespace gcstream::analysis {

// A number, or null where it is NaN or infinite (JSON has no NaN).
nlohmann::json finite_or_null(double x);
// The reverse: j[key] as a number, NaN where it is missing or null (a segmentation
// without statistics in a run whose other segmentations have them).
double number_or_nan(const nlohmann::json& j, const char* key);

// One grid point's seeds (SeedPoint) as JSON, the same record in a suite's
// seed_scatter.json and population's seed_points: {n, runs, mean, scatter, mean_err},
// plus "point" when with_point.
nlohmann::json seed_point_json(const SeedPoint& p, bool with_point);

}  // namespace gcstream::analysis
