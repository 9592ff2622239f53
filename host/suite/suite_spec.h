#pragma once
// Suite files (YAML, the conventions of run configs): a base run config, inline or a
// path, optional fixed values over it, and a grid of values for any Section:key of the
// run-config schema.
//
//   Suite:   {name: smoke, seed: 7}
//   Base:    ../SCo.yaml            # or the sections inline
//   Set:     {Gravity:solver: tree}  # one value per key over the base, not in run names
//   Grid:
//     Subhalo:model: [SCu, SCo]    # a list (or one scalar)
//     Cluster:r_p: {from: 0.5, to: 1.0, step: 0.5}      # a range, both ends included
//     Cluster:v_t:                 # per-combination lists of earlier keys
//       per: [Subhalo:model, Cluster:r_p]
//       values: {"SCu,0.5": [-17.6, 17.6], "SCo,0.5": [7.8]}
//     # or  Cluster:v_t: table1    (Table 1's v_t of each model and r_p, config/subhalo_presets)
#include <cstdint>
#include <string>
#include <vector>

namespace gcstream::suite {

struct GridAxis {
  std::string name;  // "Section:key", checked against config::parameter_schema()
  std::vector<std::string> values;  // a plain list: YAML scalar texts
  // Dependent lists: the earlier axes (or base keys) they depend on, and for each
  // combination of their values the list.
  std::vector<std::string> per;
  std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> table;
  bool table1 = false;  // Cluster:v_t from the paper's Table 1 for each Subhalo:model and Cluster:r_p
  std::string source;   // "file:line" for messages
};

struct SetValue {
  std::string key;     // "Section:key", checked against config::parameter_schema()
  std::string value;   // YAML scalar text
  std::string source;  // "file:line" for messages
};

struct SuiteSpec {
  std::string source;  // the suite file
  std::string name;
  std::int64_t seed = 1;
  std::string base_yaml;    // the base run config as YAML text
  std::string base_source;  // its file, or "SUITE.yaml:Base"
  // Set: fixed values over the base for every run, in file order. Unlike a one-value
  // grid axis they stay out of the run names, so a suite can pin a default that later
  // changed without renaming its runs. (Not Seed:value or Output:directory, which the
  // plan sets per run.)
  std::vector<SetValue> set;
  std::vector<GridAxis> grid;
  std::string grid_yaml;  // the Grid section as written, for the resolved suite
};

// Reads and checks a suite file (not the runs: see expand_grid). Throws SuiteError.
SuiteSpec load_suite(const std::string& path);
SuiteSpec parse_suite(const std::string& text, const std::string& source, const std::string& base_dir);

// The resolved suite (DIR/suite.yaml): the base config with every value written out
// inline, the grid as given; planning it again gives the identical plan.
std::string resolved_suite_yaml(const SuiteSpec& spec, const std::string& base_config_yaml);

}  // namespace gcstream::suite
