#pragma once
// DIR/slurm/array.sbatch: one array task per run of a task list, `%K` throttle, output
// and error files per task, `--signal=B:TERM@SECONDS` so a task checkpoints before its
// time limit, `--requeue`; a trap forwards TERM to gcstream and requeues the task when
// gcstream exits 75 (stopped with a checkpoint), so it continues from the checkpoint.
#include <string>
#include <vector>

namespace gcstream::suite {

struct SlurmOptions {
  std::string partition, time;  // time: HH:MM:SS, D-HH:MM:SS or MM (sbatch's forms); "" none
  int gpus_per_task = 0;
  int max_parallel = 0;  // 0: no throttle
  int signal_seconds = -1;  // -1: from the time limit (a quarter, 10 s to 5 min)
  std::vector<std::string> sbatch_args;  // passed through as #SBATCH lines
  // The environment set-up a cluster needs before gcstream runs ("module load
  // pocl hdf5", a venv's activate, exports), shell lines run in the task's shell.
  std::vector<std::string> setup;
};

// Seconds of a Slurm time limit ("01:00:00", "2-00:00:00", "30", "00:01:00"); throws
// SuiteError for text sbatch would not read.
long time_limit_seconds(const std::string& time);

struct ScriptInput {
  std::string suite_dir;   // absolute
  std::string suite_name;
  std::string gcstream;    // absolute path of the program
  std::string task_file;   // absolute: one run name per line, task i is line i + 1
  std::size_t tasks = 0;
  SlurmOptions options;
};

std::string sbatch_script(const ScriptInput& in);

}  // namespace gcstream::suite
