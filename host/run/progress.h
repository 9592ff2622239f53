#pragma once
#include <chrono>
#include <cstdio>
#include <string>

namespace gcstream::run {

// The progress report of a long command (a run, a benchmark, a suite): how far it is
// (percentage), the command's own words for where it stands, and the time left (ETA,
// from the mean rate since the start). On a terminal it is one line rewritten in place;
// when the output is not a terminal (a log file, a Slurm job) it is a plain line every
// `log_every` seconds, so logs stay short and readable while the job runs.
class Progress {
 public:
  // Progress from `start` to `total` (same units as update's `done`, e.g. Gyr or cases).
  explicit Progress(double total, std::FILE* out = stderr, double start = 0, double log_every = 30);
  void update(double done, const std::string& detail = "");
  // Erases the terminal line before the command prints a line of its own (a table row);
  // the next update redraws it.
  void clear();
  // The last report: the terminal line is completed with a newline.
  void finish();
  double elapsed_seconds() const;
  // "1h02m", "3m05s", "42s" (for ETAs and durations).
  static std::string duration(double seconds);

 private:
  std::string line(double done, const std::string& detail) const;

  double total_, start_;
  std::FILE* out_;
  bool tty_;
  double log_every_, last_print_ = 0;
  bool printed_ = false;
  double last_done_ = 0;
  std::string last_detail_;
  std::chrono::steady_clock::time_point t0_;
};

// The run's words for its progress line: "t = 3.30 / 8.00 Gyr, 109 steps/s".
std::string run_progress_detail(double t_gyr, double t_end_gyr, double steps_per_second);

}  // namespace gcstream::run
