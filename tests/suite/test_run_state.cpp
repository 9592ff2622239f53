// Where a suite's run stands (suite/run_state.h), read from its directory.
#include <catch2/catch.hpp>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "suite/run_state.h"
#include "support/temp_dir.h"

using namespace gcstream::suite;
namespace fs = std::filesystem;

namespace {

struct RunDir : gcstream::test::TempDir {
  RunDir() : TempDir("run-state") {}
  void write(const std::string& name, const std::string& text) const { std::ofstream(path / name) << text; }
};

// status.json of a run in progress in this process, last written at its start.
std::string running_status() {
  char host[256] = "";
  ::gethostname(host, sizeof host - 1);
  return std::string(R"({"state": "running", "t_gyr": 0.0, "t_end_gyr": 8.0, "wall_s": 0.1, "step": 0, "pid": )") +
         std::to_string(::getpid()) + R"(, "hostname": ")" + host +
         R"(", "updated_utc": "2026-12-17T15:15:47Z", "reason": "", "error": "", "restartable": false})";
}

const char* kHeader = "time_gyr,energy,energy_drift,wall_seconds\n";

}  // namespace

TEST_CASE("A running run's time comes from its latest diagnostics row, not only from its last status", "[suite]") {
  // status.json is rewritten at checkpoints (every 30 min of wall-clock time by default):
  // `suite status` would show t = 0 for the first half hour of every run.
  const RunDir d;
  d.write("status.json", running_status());
  d.write("diagnostics.csv", kHeader);
  CHECK(read_run_state(d.path.string()).t_gyr == 0.0);  // a header only: the status's time
  d.write("diagnostics.csv", std::string(kHeader) + "0.000000,-4.3e12,0,0.5\n1.170000,-4.3e12,-1e-7,738.6\n");
  const RunState s = read_run_state(d.path.string());
  CHECK(s.state == "running");
  CHECK(s.t_gyr == Approx(1.17));
  // A finished run keeps its status's time (its rows may end before a later --restart).
  d.write("status.json", R"({"state": "done", "t_gyr": 1.0, "t_end_gyr": 1.0, "restartable": true})");
  CHECK(read_run_state(d.path.string()).t_gyr == 1.0);
}

namespace {

// A lease record as another host would write it.
std::string foreign_lease(double heartbeat_unix, const std::string& slurm_job = "") {
  return R"({"holder": "gcstream run", "host": "node-elsewhere", "boot_id": "b", "pid": 4242, "pid_start": 7, "slurm_job": ")" +
         slurm_job + R"(", "heartbeat_unix": )" + std::to_string(heartbeat_unix) + "}";
}

std::string foreign_running_status() {
  return R"({"state": "running", "t_gyr": 0.2, "t_end_gyr": 8.0, "wall_s": 50, "step": 200, "pid": 4242, )"
         R"("hostname": "node-elsewhere", "updated_utc": "2026-12-17T15:15:47Z", "reason": "", "error": "", "restartable": true})";
}

}  // namespace

TEST_CASE("A truncated attempts.log line and a cut status.json never read as done", "[suite]") {
  // An interrupted run (t = 0.14 of 0.4 Gyr) whose last attempts line was cut after
  // "exit=" and whose status.json was cut by a full disk: atoi("") once read as exit 0.
  const RunDir d;
  d.write("checkpoint.h5", "");
  d.write("status.json", R"({"state": "running", "t_gyr": 0.14, "t_end)");
  d.write("attempts.log", "2026-12-17T15:15:47Z executor=local exit=75 log=run.err\n2026-12-17T15:20:01Z executor=local exit=");
  RunState s = read_run_state(d.path.string());
  CHECK(s.state == "interrupted");
  CHECK(s.reason == "status.json unreadable");
  CHECK(s.attempts == 1);
  CHECK(s.damaged_lines == 1);
  CHECK(s.last_exit == 75);
  // Only the cut line, and no checkpoint: it starts again.
  std::filesystem::remove(d.path / "checkpoint.h5");
  d.write("attempts.log", "2026-12-17T15:20:01Z executor=slurm job=7_1 exit=");
  s = read_run_state(d.path.string());
  CHECK(s.state == "pending");
  CHECK(s.last_exit == -1);
  // An exit 0 without a readable status is not done either: gcstream run's status is the word.
  d.write("attempts.log", "2026-12-17T15:20:01Z executor=local exit=0 log=run.err\n");
  CHECK(read_run_state(d.path.string()).state != "done");
  std::filesystem::remove(d.path / "status.json");
  CHECK(read_run_state(d.path.string()).state != "done");
  // A cut log field after a valid exit is damaged too.
  d.write("attempts.log", "2026-12-17T15:20:01Z executor=local exit=0 lo");
  CHECK(read_run_state(d.path.string()).attempts == 0);
}

TEST_CASE("A refused writer is logged as a refusal and leaves the run's state as it was", "[suite]") {
  const RunDir d;
  d.write("checkpoint.h5", "");
  d.write("status.json", R"({"state": "interrupted", "t_gyr": 0.3, "t_end_gyr": 1.0, "wall_s": 12, "reason": "signal", "restartable": true})");
  record_attempt(d.path.string(), "local", kExitInterrupted, "run.err");
  const RunState before = read_run_state(d.path.string());
  record_attempt(d.path.string(), "slurm", gcstream::io::kExitLocked, "slurm.err");
  const RunState after = read_run_state(d.path.string());
  CHECK(after.state == before.state);
  CHECK(after.state == "interrupted");
  CHECK(after.attempts == 1);
  CHECK(after.refusals == 1);
  CHECK(after.last_exit == kExitInterrupted);
  CHECK(last_line((d.path / "attempts.log").string()).find(" refused log=slurm.err") != std::string::npos);
}

TEST_CASE("A running run on another host whose heartbeat stopped is stale, a recent one runs", "[suite]") {
  const RunDir d;
  d.write("checkpoint.h5", "");
  d.write("status.json", foreign_running_status());
  const double now = gcstream::io::unix_now();
  d.write("lease.json", foreign_lease(now - 3600));
  RunState s = read_run_state(d.path.string());
  CHECK(s.state == "stale");
  CHECK_THAT(s.reason, Catch::Contains("node-elsewhere") && Catch::Contains("heartbeat"));
  d.write("lease.json", foreign_lease(now - 5));
  s = read_run_state(d.path.string());
  CHECK(s.state == "running");
  CHECK(s.held());
  // No lease at all (an older gcstream) and outputs untouched for an hour: stale as well.
  std::filesystem::remove(d.path / "lease.json");
  const auto old = std::filesystem::file_time_type::clock::now() - std::chrono::hours(1);
  std::filesystem::last_write_time(d.path / "status.json", old);
  CHECK(read_run_state(d.path.string()).state == "stale");
}

TEST_CASE("A lease of an ended process on this host reads as interrupted, a restart killed in its set-up too", "[suite]") {
  const RunDir d;
  d.write("checkpoint.h5", "");
  d.write("status.json", running_status());
  // This host and boot, a pid that no longer runs: the holder is gone.
  auto lease = gcstream::io::this_process_lease("gcstream run");
  lease.pid = 999999999;
  d.write("lease.json", R"({"host": ")" + lease.host + R"(", "boot_id": ")" + lease.boot_id +
                            R"(", "pid": 999999999, "heartbeat_unix": )" + std::to_string(lease.heartbeat_unix) + "}");
  CHECK(read_run_state(d.path.string()).state == "interrupted");
  // A restart SIGKILLed before its first status: the status still says interrupted.
  std::filesystem::remove(d.path / "lease.json");
  d.write("status.json", R"({"state": "interrupted", "t_gyr": 0.3, "t_end_gyr": 1.0, "reason": "signal", "restartable": true})");
  record_attempt(d.path.string(), "local", 137, "run.err");
  const RunState s = read_run_state(d.path.string());
  CHECK(s.state == "interrupted");
  CHECK(s.error.empty());
}

TEST_CASE("A running run's wall time counts on from its last status", "[suite]") {
  const RunDir d;
  // Written by this (live) process at its start, 100 s ago.
  char host[256] = "";
  ::gethostname(host, sizeof host - 1);
  const std::time_t t = std::time(nullptr) - 100;
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  d.write("status.json", std::string(R"({"state": "running", "t_gyr": 0.0, "t_end_gyr": 8.0, "wall_s": 5, "pid": )") +
                             std::to_string(::getpid()) + R"(, "hostname": ")" + host + R"(", "updated_utc": ")" + stamp +
                             R"(", "restartable": false})");
  const RunState s = read_run_state(d.path.string());
  CHECK(s.state == "running");
  CHECK(s.wall_s >= 104);
  CHECK(s.wall_s < 200);
}
