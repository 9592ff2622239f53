#pragma once
#include <chrono>
#include <cstdio>

namespace gcstream::run {

// A progress report: on a terminal one updating line (simulated time, steps per second,
// ETA); in a log file a plain line every `log_every` seconds.
class Progress {
 public:
  explicit Progress(double t_end_gyr, std::FILE* out = stderr, double log_every = 30);
  void update(double t_gyr, long steps_done);
  void finish();

 private:
  double t_end_;
  std::FILE* out_;
  bool tty_;
  double log_every_, last_log_ = -1e30;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace gcstream::run
