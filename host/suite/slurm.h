#pragma once
// The Slurm side of a suite: writing and submitting the array script, and what the
// scheduler knows of the recorded jobs (squeue for queued and running tasks, scontrol
// show job for finished ones; no accounting database needed).
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "suite/slurm_script.h"

namespace gcstream::suite {

struct SubmitResult {
  std::string script, task_file, job_id;  // job_id empty for a dry run
  std::size_t tasks = 0, skipped_done = 0, skipped_active = 0;
  std::vector<std::string> stale;  // left out until `suite reset`
};

// Writes DIR/slurm/array.sbatch for every run that is neither done, queued/running nor
// stale (named on `log`), of all the suite's or only of `runs` (in their order, as
// `suite run --runs`), and, unless dry_run, submits it with sbatch and records the job in the manifest.
SubmitResult submit_suite(const std::string& dir, const SlurmOptions& o, const std::vector<std::string>& runs,
                          bool dry_run, std::FILE* log);

struct SlurmTask {
  std::string state;      // PENDING, RUNNING, COMPLETED, FAILED, TIMEOUT, CANCELLED, REQUEUED, ...
  std::string exit_code;  // "0:0"
  int restarts = 0;
  std::string job_id;     // ARRAYJOB_TASK
};

// The scheduler's view of the manifest's runs (run name -> its latest task), from the
// recorded jobs; empty when none is recorded or Slurm is not reachable.
std::map<std::string, SlurmTask> slurm_tasks(const std::string& dir, const nlohmann::json& manifest);

}  // namespace gcstream::suite
