#pragma once
// The runs of a suite: the grid's cartesian product (dependent lists expanded for each
// combination of the keys they depend on), each a validated run config with its name,
// derived seed and the derived columns of Table 1.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "config/run_config.h"
#include "suite/suite_spec.h"

namespace gcstream::suite {

struct PlannedRun {
  std::string name;
  std::int64_t seed = 0;
  std::vector<std::pair<std::string, std::string>> parameters;  // grid "Section:key" -> value text
  config::RunConfig config;  // base + grid values + Seed:value, validated
  // Derived columns (with a subhalo): the model, r_p, v_t, v_circ(r_p) of the isolated
  // Dehnen subhalo and L0/Lcirc = v_t / v_circ(r_p) (docs/physics.md#table1).
  bool has_subhalo = false;
  std::string model;
  double r_p = 0, v_t = 0, v_circ = 0, L0_over_Lcirc = 0;
};

// Every run, validated; a bad value throws SuiteError naming the run and the key.
// Names must be unique. The base config must itself be valid.
std::vector<PlannedRun> expand_grid(const SuiteSpec& spec);

// The base config with the suite's Set values over it (validated), for the runs and
// the resolved suite.
config::RunConfig base_config(const SuiteSpec& spec);

}  // namespace gcstream::suite
