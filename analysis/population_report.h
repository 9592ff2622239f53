#pragma once
// The records of `gcstream population` (and the Python package's gcstream.population):
// the eq. 1 fit of each group and statistic of a results table by the ensemble sampler,
// started at the reference grid's estimate, with the grid's summary beside it, the
// sampler's diagnostics and thinned samples (for classify); a group of fewer than 3
// streams is a record without a fit that names it. Printing is the caller's: it is
// handed each record as it is made.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/population_classify.h"
#include "analysis/population_sampler.h"
#include "analysis/population_table.h"

namespace gcstream::analysis {

struct PopulationOptions {
  std::string group_by = "model";
  double segment_deg = 5;
  std::vector<std::string> statistics = population_statistics();
  std::string prior = "flat";        // flat | jeffreys
  std::string seeds = "intrinsic";   // intrinsic | separate (SeedHandling)
  SamplerOptions sampler;            // its prior is set from `prior`
  std::size_t grid_cells = 200;
};

// One group and statistic, fitted ((*record)["skipped"] false) or left out. Each is
// handed over twice: before its fit with record null (a table can name the group's runs
// without a value first), and with its record.
struct PopulationEntry {
  const Group& group;
  const std::string& statistic;
  const std::string& column;
  const nlohmann::json* record;
};

struct PopulationReport {
  // One record per group and statistic: the JSON of `gcstream population --json`.
  nlohmann::json records = nlohmann::json::array();
  // Per fitted group and statistic the streams' names, values and errors (the figure's data).
  nlohmann::json points = nlohmann::json::array();
};

// A results table as `gcstream population` takes it: a CSV file, or a suite directory's
// results.csv (throws naming the directory when it has none).
std::string population_results_path(const std::string& input);

// The fits of table `t`. Throws for an unknown statistic, a segment length <= 0, a
// missing column, bad values (as group_streams) and a fit that fails (naming the group
// and statistic).
PopulationReport population_report(const CsvTable& t, const PopulationOptions& o,
                                   const std::function<void(const PopulationEntry&)>& each = {});

}  // namespace gcstream::analysis
