#pragma once
#include <cstdio>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "integrate/force_times.h"

namespace gcstream::run {

struct RunRequest {
  std::string config_path;             // empty: the built-in quick demo
  std::vector<std::string> overrides;  // -P Section:key=value
  std::string device;
  std::string out_dir;      // replaces Output:directory
  std::string restart_dir;  // continue the run in this directory from its latest checkpoint
  std::FILE* log = stdout;  // the run log and progress line
};

// How a run ended: t_end reached; stopped early with a checkpoint (SIGTERM/SIGINT, the
// stop file, Output:max_run_time); or a restart of a run that had already reached its
// t_end (nothing was done or changed).
enum class RunEnd { done, interrupted, already_done };

struct RunSummary {
  std::string directory;
  std::size_t particles = 0;
  double t_end_gyr = 0;  // the time reached
  long steps = 0;
  double wall_seconds = 0;
  // The force work of this invocation (a restart counts from its checkpoint): steps of
  // dt_max taken, block substeps, and particle forces computed (active particles summed
  // over substeps); force_evaluations / (particles x steps_run) is the cost per step in
  // full evaluations.
  long steps_run = 0;
  std::uint64_t substeps = 0, force_evaluations = 0;
  // Where this invocation's wall time went (the forces as ForceTimes counts them).
  ForceTimes force_times;
  double observing_seconds = 0;   // diagnostics rows and snapshots
  double checkpoint_seconds = 0;
  double loop_seconds = 0;        // the whole time-step loop, the above included
  double energy_drift = 0;
  // The block steps the particles hold at the end: (step in Myr, particles), longest first.
  std::vector<std::pair<double, std::size_t>> steps_at_end;
  std::size_t snapshots = 0;
  RunEnd end = RunEnd::done;
  std::string stop_reason;  // interrupted: "signal", "stop_file" or "max_run_time"
};

}  // namespace gcstream::run
