#pragma once
// Whether a run said to be done really reached its end: its last snapshot by number, at
// the t_end of its current configuration (used_parameters.yaml, which a restart that
// raised t_end rewrote, and no earlier than the planned config.yaml's). `suite collect`
// collects only complete runs.
#include <string>

namespace gcstream::suite {

struct RunCompletion {
  bool complete = false;
  std::string reason;         // why not: "no snapshot", "last snapshot at t = 0.1 Gyr of t_end 0.4 Gyr", ...
  std::string last_snapshot;  // path
  double t_snapshot_gyr = -1, t_end_gyr = -1;
};

RunCompletion verify_completion(const std::string& run_dir);

}  // namespace gcstream::suite
