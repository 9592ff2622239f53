#pragma once
// What the scheduler knows of a suite's runs, laid over what their directories say: one
// judgement shared by `suite status`, `suite run`, `suite submit` and `suite reset`, so
// that no executor starts a run that Slurm holds and none is stranded by a holder that
// Slurm has ended.
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "suite/run_state.h"
#include "suite/slurm.h"

namespace gcstream::suite {

struct SchedulerView {
  bool reachable = false;                 // scontrol answered: a task it does not know has ended
  std::map<std::string, SlurmTask> tasks;  // run name -> its latest recorded task
  const SlurmTask* task(const std::string& run) const;
};

// Asks Slurm (scontrol) when the suite has recorded jobs; an empty view otherwise.
SchedulerView read_scheduler(const std::string& dir, const nlohmann::json& manifest);

// Queued or running: the scheduler will start or is running the task.
bool slurm_active(const std::string& state);
// Ended without finishing the run: FAILED, TIMEOUT, CANCELLED, NODE_FAIL, ...
bool slurm_ended(const std::string& state);

// The run's state with the scheduler's word laid over it where it knows more than the
// run directory; `detail` gets "slurm JOB_TASK STATE[, requeued Nx]" when it has a task.
RunState judged_run_state(const std::string& run_dir, const std::string& run, const SchedulerView& view,
                          std::string* detail = nullptr);

// Whether the scheduler holds the run (a queued or running task): no executor starts it.
bool scheduler_holds(const SchedulerView& view, const std::string& run);

}  // namespace gcstream::suite
