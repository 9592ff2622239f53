#include "run/progress.h"

#include <unistd.h>

namespace gcstream::run {

Progress::Progress(double t_end_gyr, std::FILE* out, double log_every)
    : t_end_(t_end_gyr), out_(out), tty_(::isatty(::fileno(out)) != 0), log_every_(log_every),
      start_(std::chrono::steady_clock::now()) {}

void Progress::update(double t, long steps) {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = wall > 0 ? steps / wall : 0;
  const double eta = t > 0 ? wall * (t_end_ - t) / t : 0;
  if (tty_) {
    std::fprintf(out_, "\r  t = %7.4f / %.4f Gyr  %8.1f steps/s  ETA %6.0f s ", t, t_end_, rate, eta);
    std::fflush(out_);
  } else if (wall - last_log_ >= log_every_) {
    std::fprintf(out_, "  t = %.4f / %.4f Gyr, %.1f steps/s, ETA %.0f s\n", t, t_end_, rate, eta);
    std::fflush(out_);  // a batch log is read while the run goes on
    last_log_ = wall;
  }
}

void Progress::finish() {
  if (tty_) std::fprintf(out_, "\n");
}

}  // namespace gcstream::run
