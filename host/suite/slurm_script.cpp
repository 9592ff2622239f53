#include "suite/slurm_script.h"

#include <algorithm>
#include <cstdio>
#include <regex>

#include "io/directory_lock.h"
#include "suite/run_state.h"
#include "suite/suite_error.h"

namespace gcstream::suite {
namespace {

// Single-quoted for bash.
std::string q(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

long time_limit_seconds(const std::string& t) {
  std::smatch m;
  // sbatch: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S
  static const std::regex re(R"(^(?:(\d+)-)?(\d+)(?::(\d+))?(?::(\d+))?$)");
  if (!std::regex_match(t, m, re))
    throw SuiteError("--time '" + t + "': expected HH:MM:SS (or D-HH:MM:SS, MM, MM:SS)");
  const long d = m[1].matched ? std::stol(m[1]) : 0;
  const long a = std::stol(m[2]), b = m[3].matched ? std::stol(m[3]) : -1, c = m[4].matched ? std::stol(m[4]) : -1;
  if (m[1].matched) return d * 86400 + a * 3600 + std::max(0L, b) * 60 + std::max(0L, c);
  if (c >= 0) return a * 3600 + b * 60 + c;
  if (b >= 0) return a * 60 + b;
  return a * 60;
}

std::string sbatch_script(const ScriptInput& in) {
  const auto& o = in.options;
  if (in.tasks == 0) throw SuiteError("no runs to submit");
  int signal_s = o.signal_seconds;
  if (!o.time.empty()) {
    const long limit = time_limit_seconds(o.time);
    if (signal_s < 0) signal_s = static_cast<int>(std::clamp(limit / 4, 10L, 300L));
    if (signal_s >= limit)
      throw SuiteError("--signal-seconds " + std::to_string(signal_s) + " is not below the time limit " + o.time);
  } else if (signal_s < 0) {
    signal_s = 300;
  }
  std::string s = "#!/bin/bash\n";
  s += "# gcstream suite " + in.suite_name + ": one array task per run of " + in.task_file + "\n";
  s += "# (written by `gcstream suite submit`; resubmit with it: it sends only what is not finished or running)\n";
  s += "#SBATCH --job-name=gcstream-" + in.suite_name + "\n";
  s += "#SBATCH --array=0-" + std::to_string(in.tasks - 1) + (o.max_parallel > 0 ? "%" + std::to_string(o.max_parallel) : "") + "\n";
  s += "#SBATCH --ntasks=1\n";
  s += "#SBATCH --output=" + in.suite_dir + "/slurm/logs/%A_%a.out\n";
  s += "#SBATCH --error=" + in.suite_dir + "/slurm/logs/%A_%a.err\n";
  s += "#SBATCH --open-mode=append\n";  // a requeued task appends to its files
  s += "#SBATCH --signal=B:TERM@" + std::to_string(signal_s) + "\n";
  s += "#SBATCH --requeue\n";
  if (!o.time.empty()) s += "#SBATCH --time=" + o.time + "\n";
  if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
  if (o.gpus_per_task > 0) s += "#SBATCH --gpus-per-task=" + std::to_string(o.gpus_per_task) + "\n";
  for (const auto& a : o.sbatch_args) s += "#SBATCH " + a + "\n";
  if (!o.setup.empty()) {
    s += "\n# The cluster's environment set-up (gcstream suite submit --setup / --setup-file).\n";
    for (const auto& line : o.setup) s += line + "\n";
  }
  s += R"SH(
set -u
gcstream=)SH" + q(in.gcstream) + R"SH(
suite=)SH" + q(in.suite_dir) + R"SH(
name=$(sed -n "$((SLURM_ARRAY_TASK_ID + 1))p" )SH" + q(in.task_file) + R"SH()
run="$suite/runs/$name"
log="$suite/slurm/logs/${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}.err"
echo "gcstream suite task $SLURM_ARRAY_TASK_ID: $name (job $SLURM_JOB_ID, restart ${SLURM_RESTART_COUNT:-0}) on $(hostname)"

# Fresh from the planned config, or from the checkpoint of an earlier attempt
# (the choice of gcstream suite run, suite/run_command.cpp).
if [ -f "$run/checkpoint.h5" ] || [ -f "$run/checkpoint.prev.h5" ]; then
  args=(run --restart "$run" --no-plot)
else
  args=(run "$run/config.yaml" --out "$run" -P Output:overwrite=true --no-plot)
fi

# Slurm signals this shell (B:TERM) before the time limit or on preemption: pass it on,
# gcstream writes a checkpoint and exits )SH" + std::to_string(kExitInterrupted) + R"SH(.
child=0
term=0
forward() { term=1; [ "$child" -ne 0 ] && kill -TERM "$child" 2>/dev/null; }
trap forward TERM
"$gcstream" "${args[@]}" &
child=$!
wait "$child"
rc=$?
if [ "$term" -eq 1 ]; then wait "$child"; rc=$?; fi
stamp="$(date -u +%Y-%m-%dT%H:%M:%SZ) executor=slurm job=${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}"
# Another writer held the run ()SH" + std::to_string(io::kExitLocked) + R"SH(): a refusal, not an attempt; the run is left to it.
if [ "$rc" -eq )SH" + std::to_string(io::kExitLocked) + R"SH( ]; then
  echo "$stamp refused log=$log" >> "$run/attempts.log"
  exit "$rc"
fi
echo "$stamp exit=$rc log=$log" >> "$run/attempts.log"
# Stopped with a checkpoint (75), or killed by the forwarded TERM before gcstream held
# signals (its first milliseconds: 143, nothing lost): run the task again.
if [ "$rc" -eq )SH" + std::to_string(kExitInterrupted) + R"SH( ] || { [ "$term" -eq 1 ] && [ "$rc" -eq 143 ]; }; then
  # This task only: for task 1 of array 1, SLURM_JOB_ID is 1, which names the whole array.
  echo "gcstream stopped with a checkpoint: requeueing ${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}"
  scontrol requeue "${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}"
  exit 0
fi
exit "$rc"
)SH";
  return s;
}

}  // namespace gcstream::suite
