#pragma once
// `gcstream suite reset DIR RUN...`: makes stale runs (a holder on another host that
// stopped beating, or whose Slurm task ended or is unknown) restartable from their last
// good checkpoint, or startable afresh without one. A run held by a live writer is
// refused; a done run is left as it is.
#include <string>
#include <vector>

namespace gcstream::suite {

struct ResetOutcome {
  std::string run;
  bool reset = false;   // the lease was cleared and the status made restartable
  bool refused = false; // a live writer holds it, or no such run
  std::string message;  // one line
};

std::vector<ResetOutcome> reset_runs(const std::string& dir, const std::vector<std::string>& runs);

}  // namespace gcstream::suite
