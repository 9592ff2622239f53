#include "suite/slurm.h"

#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/atomic_file.h"
#include "suite/manifest.h"
#include "suite/process.h"
#include "suite/run_command.h"
#include "suite/run_state.h"
#include "suite/scheduler_state.h"
#include "suite/suite_error.h"

namespace gcstream::suite {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : " ") + n;
  return out;
}

std::string first_line(const std::string& s) {
  std::string l = s.substr(0, s.find('\n'));
  return l.empty() ? "(no message)" : l;
}

// "KEY=value" fields of one `scontrol show job` record.
std::map<std::string, std::string> fields(const std::string& record) {
  std::map<std::string, std::string> f;
  std::stringstream ss(record);
  for (std::string tok; ss >> tok;)
    if (const auto eq = tok.find('='); eq != std::string::npos) f.emplace(tok.substr(0, eq), tok.substr(eq + 1));
  return f;
}


}  // namespace

std::map<std::string, SlurmTask> slurm_tasks(const std::string& dir, const nlohmann::json& manifest) {
  std::map<std::string, SlurmTask> out;
  if (!manifest.contains("slurm_jobs") || !on_path("scontrol")) return out;
  for (const auto& job : manifest["slurm_jobs"]) {  // oldest first: later jobs win
    const std::string id = job.value("job_id", "");
    const auto names = read_lines((fs::path(dir) / job.value("task_file", "")).string());
    if (id.empty()) continue;
    // scontrol knows running and recently finished tasks (MinJobAge); one record each.
    const auto r = run_process({"scontrol", "-o", "show", "job", id});
    if (r.status != 0) continue;
    std::stringstream ss(r.out);
    for (std::string line; std::getline(ss, line);) {
      auto f = fields(line);
      if (!f.count("ArrayTaskId")) continue;
      // A pending remainder is one record "ArrayTaskId=3-5%2": expand it.
      const std::string tasks = f["ArrayTaskId"];
      std::vector<long> ids;
      std::stringstream ts(tasks.substr(0, tasks.find('%')));
      for (std::string part; std::getline(ts, part, ',');) {
        const auto dash = part.find('-');
        const long a = std::atol(part.c_str()), b = dash == std::string::npos ? a : std::atol(part.c_str() + dash + 1);
        for (long t = a; t <= b; ++t) ids.push_back(t);
      }
      for (long t : ids) {
        if (t < 0 || static_cast<std::size_t>(t) >= names.size()) continue;
        SlurmTask task;
        task.state = f["JobState"];
        task.exit_code = f["ExitCode"];
        task.restarts = std::atoi(f["Restarts"].c_str());
        task.job_id = id + "_" + std::to_string(t);
        out[names[static_cast<std::size_t>(t)]] = task;
      }
    }
  }
  return out;
}

SubmitResult submit_suite(const std::string& dir_in, const SlurmOptions& o, const std::vector<std::string>& runs,
                          bool dry_run, std::FILE* log) {
  const std::string dir = fs::absolute(dir_in).lexically_normal().string();
  auto manifest = read_manifest(dir);
  const SchedulerView scheduler = read_scheduler(dir, manifest);
  SubmitResult res;
  std::vector<std::string> names;
  for (const auto& r : named_runs(manifest, dir, runs)) {
    const std::string name = r.at("name");
    const RunState s = judged_run_state(run_directory(dir, r), name, scheduler);
    if (s.state == "done") ++res.skipped_done;
    else if (scheduler_holds(scheduler, name) || s.state == "running") ++res.skipped_active;
    else if (s.state == "stale") res.stale.push_back(name);
    else names.push_back(name);
  }
  if (log && !res.stale.empty())
    std::fprintf(log, "%zu stale runs left out (a holder that stopped beating: gcstream suite reset %s RUN...): %s\n",
                 res.stale.size(), dir.c_str(), join(res.stale).c_str());
  res.tasks = names.size();
  if (names.empty()) return res;

  const std::size_t k = manifest["slurm_jobs"].size() + 1;
  fs::create_directories(fs::path(dir) / "slurm" / "logs");
  res.task_file = (fs::path(dir) / "slurm" / ("tasks-" + std::to_string(k) + ".txt")).string();
  std::string list;
  for (const auto& n : names) list += n + "\n";
  ScriptInput in{dir, manifest.value("suite", "suite"), self_executable(), res.task_file, names.size(), o};
  const std::string script = sbatch_script(in);  // checks the options before anything is written
  io::write_text_file(res.task_file, list);
  res.script = (fs::path(dir) / "slurm" / "array.sbatch").string();
  io::write_text_file(res.script, script);
  fs::permissions(res.script, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec, fs::perm_options::add);
  if (dry_run) return res;

  if (!on_path("sbatch"))
    throw SuiteError("sbatch not found on PATH (is this a Slurm login node?); the script is " + res.script +
                     " (--dry-run writes it without submitting)");
  const auto r = run_process({"sbatch", "--parsable", res.script});
  if (r.status != 0) throw SuiteError("sbatch refused the job: " + first_line(r.err.empty() ? r.out : r.err));
  const std::string id_line = first_line(r.out);
  res.job_id = id_line.substr(0, id_line.find(';'));
  const std::time_t t = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  manifest["slurm_jobs"].push_back({{"job_id", res.job_id}, {"task_file", fs::relative(res.task_file, dir).string()},
                                    {"runs", names}, {"submitted_utc", stamp}});
  write_manifest(dir, manifest);
  if (log) std::fprintf(log, "submitted job %s: %zu array tasks\n", res.job_id.c_str(), names.size());
  return res;
}

}  // namespace gcstream::suite
