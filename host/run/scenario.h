#pragma once
#include <memory>
#include <string>
#include <vector>

#include "config/run_config.h"
#include "io/snapshot.h"
#include "potential/potential.h"

namespace gcstream::run {

// What a run starts from, built from its configuration: the particles (galactocentric,
// double precision, with ids and components), the host galaxy, and what was done.
struct Scenario {
  io::Snapshot initial;
  potential::PotentialPtr host;   // null: no host galaxy (isolated); potential::make_host_galaxy
  std::vector<std::string> log;  // one line per decision, for the run log
};

// Samples the subhalo (+ optional stellar component) and the GC and places them:
// the subhalo (or an in-situ GC) on its host orbit, the GC at r_p with v_t inside the
// subhalo in the plane of the subhalo's orbit; each system's centre-of-mass motion is
// removed before the shift. Or reads InitialConditions:file when set.
Scenario build_scenario(const config::RunConfig& cfg);

}  // namespace gcstream::run
