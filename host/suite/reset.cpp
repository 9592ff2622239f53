#include "suite/reset.h"

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/directory_lock.h"
#include "io/run_directory.h"
#include "suite/manifest.h"
#include "suite/scheduler_state.h"

namespace gcstream::suite {
namespace {

namespace fs = std::filesystem;

const nlohmann::json* find_run(const nlohmann::json& manifest, const std::string& name) {
  for (const auto& r : manifest["runs"])
    if (r.at("name") == name) return &r;
  return nullptr;
}

// status.json as "interrupted" (reason "reset") where a checkpoint exists to continue
// from; without one it is removed, and the run starts afresh.
void make_restartable(const io::RunDirectory& rd, bool restartable) {
  std::error_code ec;
  if (!restartable) {
    fs::remove(rd.status(), ec);
    return;
  }
  nlohmann::ordered_json j;
  if (std::ifstream in(rd.status()); in) {
    try {
      j = nlohmann::ordered_json::parse(in);
    } catch (const nlohmann::json::exception&) {
      j = nlohmann::ordered_json::object();
    }
  }
  j["state"] = "interrupted";
  j["reason"] = "reset";
  j["restartable"] = true;
  io::write_text_file(rd.status(), j.dump(2) + "\n");
}

ResetOutcome reset_one(const std::string& dir, const nlohmann::json& manifest, const SchedulerView& view,
                       const std::string& name) {
  ResetOutcome o;
  o.run = name;
  const nlohmann::json* r = find_run(manifest, name);
  if (!r) {
    o.refused = true, o.message = "no run " + name + " in suite " + dir;
    return o;
  }
  const std::string run_dir = run_directory(dir, *r);
  const auto lock = io::DirectoryLock::try_flock(run_dir);
  if (!lock) {
    o.refused = true, o.message = "in use on this host; not reset";
    return o;
  }
  const RunState s = judged_run_state(run_dir, name, view);
  if (s.state == "running" || scheduler_holds(view, name)) {
    o.refused = true;
    o.message = "running (" + (s.lease ? io::describe_lease(*s.lease, io::unix_now()) : "Slurm task " + view.task(name)->job_id) +
                "); stop it first (touch " + run_dir + "/stop, or scancel)";
    return o;
  }
  if (s.state == "done") {
    o.message = "done; nothing to reset";
    return o;
  }
  const io::RunDirectory rd(run_dir);
  std::error_code ec;
  const bool had_lease = fs::remove(fs::path(run_dir) / io::kLeaseFileName, ec);
  if (s.state != "stale" && !had_lease) {
    o.message = s.state + "; nothing to reset (suite run and submit take it as it is)";
    return o;
  }
  make_restartable(rd, s.restartable);
  o.reset = true;
  o.message = s.restartable ? "reset: restartable from its checkpoint" : "reset: no checkpoint, it starts afresh";
  return o;
}

}  // namespace

std::vector<ResetOutcome> reset_runs(const std::string& dir, const std::vector<std::string>& runs) {
  const auto manifest = read_manifest(dir);
  const SchedulerView view = read_scheduler(dir, manifest);
  std::vector<ResetOutcome> out;
  for (const auto& name : runs) out.push_back(reset_one(dir, manifest, view, name));
  return out;
}

}  // namespace gcstream::suite
