#pragma once
// DIR/manifest.json: the suite's runs (name, directory, seed, grid parameters, the
// derived columns model, r_p, v_t, v_circ, L0_over_Lcirc, the last known state) and
// the Slurm jobs submitted for it. Written atomically.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "suite/grid.h"

namespace gcstream::suite {

nlohmann::json make_manifest(const SuiteSpec& spec, const std::vector<PlannedRun>& runs);

// Throws SuiteError when DIR holds no readable manifest.
nlohmann::json read_manifest(const std::string& dir);
void write_manifest(const std::string& dir, const nlohmann::json& manifest);

// A run's directory (absolute or relative to the process' working directory).
std::string run_directory(const std::string& dir, const nlohmann::json& run);

// The manifest's runs in its order, or, given names (--runs), only those in the names'
// order; a name the suite lacks or one given twice throws SuiteError before anything starts.
std::vector<nlohmann::json> named_runs(const nlohmann::json& manifest, const std::string& dir,
                                       const std::vector<std::string>& names);

}  // namespace gcstream::suite
