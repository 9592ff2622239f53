#pragma once
#include <cstdio>
#include <string>
#include <vector>

namespace gcstream::run {

struct RunRequest {
  std::string config_path;             // empty: the built-in quick demo
  std::vector<std::string> overrides;  // -P Section:key=value
  std::string device;
  std::string out_dir;      // replaces Output:directory
  std::string restart_dir;  // continue the run in this directory from its latest checkpoint
  std::FILE* log = stdout;  // the run log and progress line
};

struct RunSummary {
  std::string directory;
  std::size_t particles = 0;
  double t_end_gyr = 0;
  long steps = 0;
  double wall_seconds = 0;
  double energy_drift = 0;
  std::size_t snapshots = 0;
  bool interrupted = false;  // stopped by SIGTERM/SIGINT after writing a checkpoint
};

// The whole run: configuration, initial conditions (or the checkpoint), the block-step
// integration with the host field, and the observers (snapshots, diagnostics CSV,
// checkpoints, progress). An existing, non-empty output directory is refused unless
// Output:overwrite is set or it is being restarted.
RunSummary run_simulation(const RunRequest& request);

}  // namespace gcstream::run
