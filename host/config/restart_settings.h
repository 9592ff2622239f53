#pragma once
// What `gcstream run --restart DIR -P ...` may change; each schema entry says it
// (ParamSpec::on_restart in config/run_config.h). The checkpoint holds a system (particles,
// host galaxy, set-up): keys that describe it are refused. Outputs, t_end, the wall-clock
// limit and the force solver may change freely. The step hierarchy (Integration:dt_max,
// levels, long_levels, fixed_step, eta, long_eta, host_orbit_criterion) may change because a checkpoint is a
// synchronisation point: the integrator re-chooses every level there, as at a fresh
// start (the continuation is then no longer bitwise the uninterrupted run).
#include <cstdint>
#include <string>
#include <vector>

#include "config/run_config.h"

namespace gcstream::config {

struct RestartPlan {
  std::vector<std::string> changes;  // "Integration:levels 6 -> 1", one per changed key
  bool relevel = false;              // the step hierarchy changed: choose levels afresh
  std::int64_t step = 0;             // the checkpoint's time in steps of the new dt_max
};

// Compares the run's saved parameters with the restart's; `checkpoint_step` counts
// steps of the saved dt_max. Throws ConfigError (one line naming the key) for a change
// a restart cannot make: a key of the simulated system, Output:directory, a t_end
// before the checkpoint, or a dt_max that the checkpoint's time is not a multiple of.
RestartPlan plan_restart(const RunConfig& saved, const RunConfig& now, std::int64_t checkpoint_step);

}  // namespace gcstream::config
