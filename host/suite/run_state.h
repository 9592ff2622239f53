#pragma once
// Where one run of a suite stands, from its directory: RUN_DIR/status.json (written by
// `gcstream run`), RUN_DIR/lease.json (who holds it now: io/directory_lock.h),
// RUN_DIR/attempts.log (one line per finished attempt or refusal, written by the
// executors: local or the Slurm script) and the checkpoint. The scheduler's view is laid
// over it by suite/scheduler_state.h.
#include <optional>
#include <string>

#include "io/directory_lock.h"

namespace gcstream::suite {

struct RunState {
  // pending | running | done | failed | interrupted | stale (a holder on another host
  // that stopped beating, or whose scheduler task ended or is unknown: `suite reset`)
  std::string state = "pending";
  double t_gyr = -1, t_end_gyr = -1, wall_s = -1;  // < 0: unknown; a running run's wall_s counts on to now
  bool restartable = false;      // a checkpoint exists
  std::string error;             // failed: the error line
  std::string reason;            // interrupted: signal | stop_file | max_run_time | killed ...; stale: why
  int attempts = 0;              // finished attempts recorded (refusals and damaged lines not counted)
  int refusals = 0;              // writers refused because another held the run
  int damaged_lines = 0;         // attempts.log lines that do not parse (a cut write)
  int last_exit = -1;            // exit status of the last attempt (-1: none)
  std::string last_log;          // the log named by the last attempt (its stderr)
  std::string hostname;
  long pid = 0;
  std::optional<io::Lease> lease;  // the holder's record, when one is left
  io::LeaseVerdict lease_verdict = io::LeaseVerdict::ended;
  bool held() const { return lease && lease_verdict == io::LeaseVerdict::live; }
};

RunState read_run_state(const std::string& run_dir);

// One line for RUN_DIR/attempts.log: "UTC executor=E exit=N log=PATH", or for a writer
// refused because another held the run (exit_status kExitLocked) "UTC executor=E
// refused log=PATH", which never counts as an attempt.
void record_attempt(const std::string& run_dir, const std::string& executor, int exit_status, const std::string& log);

// The last non-empty line of a text file ("" when missing).
std::string last_line(const std::string& path);

// Exit status of `gcstream run` when it stopped with a checkpoint (SIGTERM, stop file,
// max_run_time): sysexits' EX_TEMPFAIL.
constexpr int kExitInterrupted = 75;

}  // namespace gcstream::suite
