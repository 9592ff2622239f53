#include "run/checkpoint_policy.h"

#include "run/stop_signal.h"

namespace gcstream::run {

const char* reason_word(StopReason r) {
  switch (r) {
    case StopReason::none: return "";
    case StopReason::signal: return "signal";
    case StopReason::stop_file: return "stop_file";
    case StopReason::max_run_time: return "max_run_time";
  }
  return "";
}

CheckpointPolicy CheckpointPolicy::from_config(const config::RunConfig& cfg) {
  CheckpointPolicy p;
  p.interval_s = 60 * cfg.real("Output", "checkpoint_interval");
  p.max_run_time_hours = cfg.real("Output", "max_run_time");
  return p;
}

StopConditions::StopConditions(const io::RunDirectory& dir, const CheckpointPolicy& policy)
    : dir_(dir), policy_(policy), start_(Clock::now()), last_checkpoint_(start_) {}

StopReason StopConditions::check() {
  if (stop_requested()) return StopReason::signal;
  if (dir_.take_stop_request()) return StopReason::stop_file;
  if (policy_.max_run_time_hours > 0 &&
      std::chrono::duration<double>(Clock::now() - start_).count() >= 3600 * policy_.max_run_time_hours)
    return StopReason::max_run_time;
  return StopReason::none;
}

bool StopConditions::checkpoint_due() const {
  return std::chrono::duration<double>(Clock::now() - last_checkpoint_).count() > policy_.interval_s;
}

void StopConditions::checkpoint_written() { last_checkpoint_ = Clock::now(); }

}  // namespace gcstream::run
