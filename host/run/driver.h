#pragma once
// The run driver, in phases as SWIFT's main loop: set up (a new run from its scenario,
// or a restart from the latest checkpoint), step (to the next synchronisation: one
// Integration:dt_max, or more with long_levels), observe (diagnostics rows and
// snapshots on their schedule), checkpoint (every
// Output:checkpoint_interval, at a stop and at the end). Each module reads its own
// parameters (from_config) and saves and restores its own checkpoint state:
//   the clock (run_clock.h), the integrator (integrate/block_step.h), the force solver
//   (gravity/force_solver_choice.h, no state), the reference anchor (force_reference.h),
//   the diagnostics (diagnostics.h), the outputs (outputs.h) and the checkpoint policy
//   and stop conditions (checkpoint_policy.h).
// The run directory's status.json (run_status.h) says how far it is and how it ended.
#include <memory>

#include "run/run.h"

namespace gcstream::run {

class RunDriver {
 public:
  explicit RunDriver(RunRequest request);
  ~RunDriver();
  RunDriver(const RunDriver&) = delete;
  RunDriver& operator=(const RunDriver&) = delete;

  // Sets up, then steps to t_end or to a stop, observing and checkpointing on the way.
  // Throws std::runtime_error (one line) on failure; once the run has taken over its
  // directory, the failure is also recorded in status.json (state "failed").
  RunSummary run();

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace gcstream::run
