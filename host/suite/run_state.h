#pragma once
// Where one run of a suite stands, from its directory: RUN_DIR/status.json (written by
// `gcstream run`), RUN_DIR/attempts.log (one line per finished attempt, written by the
// executors: local or the Slurm script) and the checkpoint.
#include <string>

namespace gcstream::suite {

struct RunState {
  std::string state = "pending";  // pending | running | done | failed | interrupted
  double t_gyr = -1, t_end_gyr = -1, wall_s = -1;  // < 0: unknown
  bool restartable = false;      // a checkpoint exists
  std::string error;             // failed: the error line
  std::string reason;            // interrupted: signal | stop_file | max_run_time
  int attempts = 0;              // finished attempts recorded
  int last_exit = -1;            // exit status of the last attempt (-1: none)
  std::string last_log;          // the log named by the last attempt (its stderr)
  std::string hostname;
  long pid = 0;
};

RunState read_run_state(const std::string& run_dir);

// One line for RUN_DIR/attempts.log: "UTC executor=E exit=N log=PATH".
void record_attempt(const std::string& run_dir, const std::string& executor, int exit_status, const std::string& log);

// The last non-empty line of a text file ("" when missing).
std::string last_line(const std::string& path);

// Exit status of `gcstream run` when it stopped with a checkpoint (SIGTERM, stop file,
// max_run_time): sysexits' EX_TEMPFAIL.
constexpr int kExitInterrupted = 75;

}  // namespace gcstream::suite
