#pragma once
// `gcstream suite collect DIR`'s table: every finished run's final snapshot (verified:
// the last by number, at the t_end of the run's current configuration;
// suite/run_completion.h) through the analysis of `gcstream analyze`
// (analysis/analyze_report.h), cached in RUN_DIR/analysis.json under the snapshot's
// size and time stamp and the options, into DIR/results.csv and DIR/results.json
// (analysis/results_table.h). Runs without a stream are listed with the reason. Grid
// points run with several seeds (Seed:value in the grid) get the mean and the scatter
// between seeds, in DIR/seed_scatter.json. Each run's end (r_com) and its subhalo's life
// (mass within 3 kpc, disruption time) come from its diagnostics.csv.
// Here rather than in host/suite/, which does not depend on analysis/: analysis/ reads
// the suite's manifest and run states (suite/ -> config, io, potential, util: no cycle).
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/results_table.h"

namespace gcstream::analysis {

// One run as collected, handed to the caller as soon as its record is made.
struct CollectedRun {
  enum class Outcome {
    unfinished,  // not done (record["reason"]: "not finished (STATE)")
    incomplete,  // said done, but its last snapshot is not at t_end (record["reason"])
    measured,    // its final snapshot analysed (record["status"] "ok": a stream)
  };
  const nlohmann::json& record;
  Outcome outcome;
  // incomplete: why (suite::RunCompletion's reason); measured: why diagnostics.csv gave
  // no history columns, "" when it did.
  std::string note;
};

struct Collection {
  std::string dir;
  std::vector<double> segment_deg;
  std::vector<std::string> grid_keys;  // the manifest's
  nlohmann::json results = nlohmann::json::array();  // one record per run, in the manifest's order
  std::vector<std::string> unfinished;  // not done, or said done without reaching t_end
  std::size_t analyzed = 0, cached = 0, streams = 0;
  SeedScatter seeds;  // filled by write_results_table
};

// The records of DIR's runs (writing only the runs' analysis.json caches). Throws
// suite::SuiteError when DIR holds no manifest, std::runtime_error for a snapshot that
// cannot be analysed.
Collection collect_runs(const std::string& dir, const std::vector<double>& segment_deg,
                        const std::function<void(const CollectedRun&)>& each = {});

// DIR/results.csv and DIR/results.json, and c.seeds from the table written.
void write_results_table(Collection& c);
// DIR/seed_scatter.json from c.seeds, or its removal when there is none (a suite
// re-planned without seeds).
void write_seed_scatter(const Collection& c);

// All three: what `gcstream suite collect` writes, without its table.
Collection collect_suite(const std::string& dir, const std::vector<double>& segment_deg);

}  // namespace gcstream::analysis
