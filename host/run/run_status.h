#pragma once
// RUN_DIR/status.json: where a run stands, for suites and batch scripts. A contract:
// the keys and the words of `state` and `reason` are read by other programs.
//   state        "running" | "done" | "failed" | "interrupted"
//   t_gyr        simulated time reached; t_end_gyr the run's end time
//   wall_s       wall-clock seconds summed over every invocation of this run
//   step         steps of Integration:dt_max done
//   pid, hostname, updated_utc (ISO 8601, "2026-12-17T10:05:00Z")
//   reason       when interrupted: "signal" | "stop_file" | "max_run_time"; else ""
//   error        one line when failed; else ""
//   restartable  a checkpoint exists to continue from
// Written atomically at the start, at each checkpoint and at the exit.
#include <string>

#include "io/run_directory.h"

namespace gcstream::run {

struct RunStatus {
  std::string state = "running";
  double t_gyr = 0, t_end_gyr = 0;
  double wall_s = 0;
  long step = 0;
  std::string reason, error;
  bool restartable = false;
};

// The JSON text, with this process's pid, host name and the current UTC time.
std::string status_json(const RunStatus& s);

void write_status(const io::RunDirectory& dir, const RunStatus& s);

// wall_s of the run's status.json (the time earlier invocations spent); 0 when the
// file is missing or unreadable (a run directory from before status files).
double previous_wall_seconds(const io::RunDirectory& dir);

// state of the run's status.json; "" when the file is missing or unreadable.
std::string recorded_state(const io::RunDirectory& dir);

}  // namespace gcstream::run
