#include "suite/scheduler_state.h"

#include "suite/process.h"

namespace gcstream::suite {

const SlurmTask* SchedulerView::task(const std::string& run) const {
  const auto it = tasks.find(run);
  return it == tasks.end() ? nullptr : &it->second;
}

SchedulerView read_scheduler(const std::string& dir, const nlohmann::json& manifest) {
  SchedulerView v;
  if (!manifest.contains("slurm_jobs") || manifest["slurm_jobs"].empty() || !on_path("scontrol")) return v;
  v.reachable = run_process({"scontrol", "ping"}).status == 0;
  if (v.reachable) v.tasks = slurm_tasks(dir, manifest);
  return v;
}

bool slurm_active(const std::string& state) {
  return state == "PENDING" || state == "RUNNING" || state == "REQUEUED" || state == "CONFIGURING" ||
         state == "COMPLETING" || state == "SUSPENDED" || state == "REQUEUE_HOLD" || state == "REQUEUE_FED" ||
         state == "RESIZING" || state == "SIGNALING" || state == "STAGE_OUT";
}

bool slurm_ended(const std::string& state) {
  return state == "FAILED" || state == "TIMEOUT" || state == "CANCELLED" || state == "NODE_FAIL" ||
         state == "OUT_OF_MEMORY" || state == "PREEMPTED" || state == "BOOT_FAIL" || state == "DEADLINE" ||
         state == "COMPLETED";
}

bool scheduler_holds(const SchedulerView& view, const std::string& run) {
  const SlurmTask* t = view.task(run);
  return t && slurm_active(t->state);
}

RunState judged_run_state(const std::string& run_dir, const std::string& run, const SchedulerView& view,
                          std::string* detail) {
  RunState s = read_run_state(run_dir);
  const SlurmTask* t = view.task(run);
  if (t && detail)
    *detail = "slurm " + t->job_id + " " + t->state + (t->restarts ? ", requeued " + std::to_string(t->restarts) + "x" : "");
  if (s.state == "done") return s;
  // A holder on this host and boot is judged by its pid, which no scheduler overrules.
  if (s.lease && io::lease_of_this_boot(*s.lease)) return s;
  const bool slurm_holder = s.lease && !s.lease->slurm_job.empty();
  if (t && slurm_active(t->state)) {
    if (t->state == "RUNNING" || t->state == "COMPLETING" || t->state == "CONFIGURING") s.state = "running";
    else if (!s.held()) s.state = "pending";  // queued again (a requeue): the task will continue it
    return s;
  }
  const bool ended = t && slurm_ended(t->state) && t->state != "COMPLETED";
  if (slurm_holder && (s.state == "running" || s.state == "stale")) {
    if (t && t->job_id == s.lease->slurm_job && slurm_ended(t->state)) {
      // The holder's task has ended: its process is gone, whatever its last heartbeat said.
      s.state = s.restartable ? "interrupted" : "failed";
      s.lease_verdict = io::LeaseVerdict::ended;
      if (s.state == "failed" && s.error.empty()) s.error = "slurm " + t->state + " (exit " + t->exit_code + ")";
      if (s.state == "interrupted") s.reason = "slurm " + t->state;
    } else if (view.reachable) {
      s.state = "stale";
      s.reason = "its holder's Slurm task " + s.lease->slurm_job + " is unknown to the scheduler";
    }
    return s;
  }
  if (ended && (s.state == "running" || s.state == "pending")) {
    s.state = s.restartable ? "interrupted" : "failed";
    if (s.state == "failed" && s.error.empty()) s.error = "slurm " + t->state + " (exit " + t->exit_code + ")";
  }
  return s;
}

}  // namespace gcstream::suite
