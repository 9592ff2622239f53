#pragma once
// The run's clock: whole steps of Integration:dt_max from 0 to Integration:t_end. Every
// observation and checkpoint falls on a whole step, where the integrator synchronises
// all particles (its block steps are finer, or with long_levels up to 2^long_levels
// clock steps long).
#include <cmath>

#include "config/run_config.h"
#include "io/checkpoint.h"
#include "units.h"

namespace gcstream::run {

struct RunClock {
  double dt = 0;         // dt_max in internal time units
  long total_steps = 1;  // t_end / dt_max, at least one
  long step = 0;

  static RunClock from_config(const config::RunConfig& cfg) {
    RunClock c;
    c.dt = cfg.real("Integration", "dt_max") / units::time_unit_myr;
    c.total_steps = std::max(1L, std::lround(cfg.real("Integration", "t_end") / units::time_unit_gyr / c.dt));
    return c;
  }
  double time() const { return static_cast<double>(step) * dt; }
  double time_gyr() const { return time() * units::time_unit_gyr; }
  double end_gyr() const { return static_cast<double>(total_steps) * dt * units::time_unit_gyr; }
  bool done() const { return step >= total_steps; }

  // Checkpoint state: Step, in steps of the dt_max the run had when it was written (a
  // restart with another dt_max converts it: config::plan_restart).
  void dump(io::Checkpoint& cp) const { cp.integers["Step"] = step; }
};

}  // namespace gcstream::run
