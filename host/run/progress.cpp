#include "run/progress.h"

#include <algorithm>
#include <cmath>

#include <unistd.h>

namespace gcstream::run {
namespace {

constexpr double kTerminalRefresh = 0.25;  // seconds between redraws of the terminal line

}  // namespace

Progress::Progress(double total, std::FILE* out, double start, double log_every)
    : total_(total), start_(start), out_(out), tty_(::isatty(::fileno(out)) != 0), log_every_(log_every),
      t0_(std::chrono::steady_clock::now()) {}

double Progress::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

std::string Progress::duration(double s) {
  char buf[32];
  const long t = std::lround(std::max(0.0, s));
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, t / 60 % 60);
  else if (t >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

std::string Progress::line(double done, const std::string& detail) const {
  const double span = total_ - start_, wall = elapsed_seconds();
  const double fraction = span > 0 ? std::clamp((done - start_) / span, 0.0, 1.0) : 1.0;
  // No ETA before a second of work: the first steps include start-up costs.
  std::string eta = "--";
  if (fraction > 0 && wall >= 1) eta = duration(wall * (1 - fraction) / fraction);
  char pct[16];
  std::snprintf(pct, sizeof pct, "%3.0f%%", 100 * fraction);
  std::string s = std::string("  ") + pct;
  if (!detail.empty()) s += "  " + detail;
  return s + "  elapsed " + duration(wall) + ", ETA " + eta;
}

void Progress::update(double done, const std::string& detail) {
  const double wall = elapsed_seconds();
  last_done_ = done;
  last_detail_ = detail;
  if (tty_) {
    if (printed_ && wall - last_print_ < kTerminalRefresh) return;
    // \033[K clears what a longer previous line left on the right.
    std::fprintf(out_, "\r%s\033[K", line(done, detail).c_str());
  } else {
    if (wall - last_print_ < log_every_) return;
    std::fprintf(out_, "%s\n", line(done, detail).c_str());
  }
  std::fflush(out_);  // a batch log is read while the job goes on
  last_print_ = wall;
  printed_ = true;
}

void Progress::clear() {
  if (!tty_ || !printed_) return;
  std::fprintf(out_, "\r\033[K");
  std::fflush(out_);
  printed_ = false;
}

void Progress::finish() {
  // The terminal line shows where the job ended, not its last throttled redraw.
  if (tty_ && printed_) std::fprintf(out_, "\r%s\033[K\n", line(last_done_, last_detail_).c_str());
  std::fflush(out_);
}

std::string run_progress_detail(double t, double t_end, double rate) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "t = %.3f / %.3f Gyr, %.0f steps/s", t, t_end, rate);
  return buf;
}

}  // namespace gcstream::run
