#pragma once
// When a run writes a checkpoint and when it stops before t_end, as SWIFT's restart
// settings decide it: a checkpoint every Output:checkpoint_interval of wall-clock time,
// and a clean stop (checkpoint, exit status 75) on SIGTERM or SIGINT (a batch system's
// time limit, Ctrl-C), on a file named `stop` in the run directory, or when this
// invocation has run for Output:max_run_time hours.
#include <chrono>

#include "config/run_config.h"
#include "io/run_directory.h"

namespace gcstream::run {

enum class StopReason { none, signal, stop_file, max_run_time };
// The status file's words: "", "signal", "stop_file", "max_run_time".
const char* reason_word(StopReason r);

struct CheckpointPolicy {
  double interval_s = 1800;       // wall-clock seconds between checkpoints
  double max_run_time_hours = 0;  // 0: no limit
  // Output:checkpoint_interval (minutes), Output:max_run_time (hours).
  static CheckpointPolicy from_config(const config::RunConfig& cfg);
};

class StopConditions {
 public:
  // Both clocks start here. The signal handlers are the process's: RunDriver::run installs
  // them before the set-up, so that a stop during it is seen at the first check.
  StopConditions(const io::RunDirectory& dir, const CheckpointPolicy& policy);

  // The first reason to stop that holds now (a stop file found is removed, so that the
  // restart does not stop at once); none to go on. Costs one stat without a limit hit.
  StopReason check();
  // A periodic checkpoint is due (then call checkpoint_written()).
  bool checkpoint_due() const;
  void checkpoint_written();

 private:
  using Clock = std::chrono::steady_clock;
  io::RunDirectory dir_;
  CheckpointPolicy policy_;
  Clock::time_point start_, last_checkpoint_;
};

}  // namespace gcstream::run
