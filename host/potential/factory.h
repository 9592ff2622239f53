#pragma once
// The one place that turns a configuration's HostGalaxy section into a potential: runs,
// `gcstream potential`, the host-field bench and the analysis of a run all use it, so
// a run and its analysis see the same galaxy.
#include <string>
#include <utility>
#include <vector>

#include "config/run_config.h"
#include "potential/multipole.h"
#include "potential/potential.h"

namespace gcstream::potential {

// HostGalaxy:model (DB98 | galpot | none) and HostGalaxy:galpot_file, plus the
// resolution of the GalPot multipole (the engine's default unless a tool asks).
struct HostGalaxySpec {
  std::string model = "DB98";
  std::string galpot_file;
  MultipoleGrid grid;

  static HostGalaxySpec from_config(const config::RunConfig& cfg);
  // From the flat "Section:key" -> value parameters a snapshot carries (its run's used
  // parameters); a snapshot without them is taken to be a DB98 run, as runs default to.
  static HostGalaxySpec from_parameters(const std::vector<std::pair<std::string, std::string>>& parameters);
  // For a tool's --model FILE option: the GalPot file, or DB98 when empty.
  static HostGalaxySpec from_model_option(const std::string& galpot_file);
  // What the spec names, for reports: "built-in DB98 model 1", the file, or "none".
  std::string label() const;
  bool operator==(const HostGalaxySpec& o) const;
  bool operator!=(const HostGalaxySpec& o) const { return !(*this == o); }
};

// The host galaxy: DB98 model 1 (built in), a GalPot parameter file, or null for
// "none" (an isolated run). Throws std::invalid_argument (one line naming the file and
// the problem) for an unreadable GalPot file, or an unknown model name.
PotentialPtr make_host_galaxy(const HostGalaxySpec& spec);
PotentialPtr make_host_galaxy(const config::RunConfig& cfg);

}  // namespace gcstream::potential
