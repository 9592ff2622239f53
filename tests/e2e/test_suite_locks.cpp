// Suites that cannot corrupt themselves: one executor per suite directory, one writer per
// run directory, no local start of what Slurm holds, stale holders shown and reset.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "e2e/suite_support.h"

namespace {

// Two short runs (short_runs_suite).
fs::path plan_two_runs(const std::string& name) {
  const fs::path root = fresh_dir(name);
  fs::create_directories(root);
  std::ofstream(root / "locks.yaml") << short_runs_suite("locks", "[-11.7, 11.7]");
  const auto r = run_gcstream("suite plan " + (root / "locks.yaml").string() + " --out " + (root / "suite").string());
  REQUIRE(r.status == 0);
  return root;
}

std::vector<fs::path> run_dirs(const fs::path& suite) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(suite / "runs")) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  REQUIRE(out.size() == 2);
  return out;
}

pid_t start_suite_run(const fs::path& suite, const fs::path& log) {
  std::fflush(stdout);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::freopen(log.c_str(), "w", stdout);
    ::execl(GCSTREAM_EXE, GCSTREAM_EXE, "suite", "run", suite.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// A lease of a holder on another host, its heartbeat `age_s` ago.
std::string foreign_lease(double age_s) {
  const double now = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  return R"({"holder": "gcstream run", "host": "node-elsewhere", "boot_id": "b", "pid": 4242, "slurm_job": "", "heartbeat_unix": )" +
         std::to_string(now - age_s) + "}";
}

}  // namespace

TEST_CASE("Two suite run on one directory: the second is refused, and no run is started twice") {
  const fs::path root = plan_two_runs("two-executors"), suite = root / "suite";
  const auto runs = run_dirs(suite);
  const pid_t first = start_suite_run(suite, root / "first.log");
  for (int k = 0; k < 3000 && !fs::exists(runs[0] / "snapshot_000.hdf5"); ++k) ::usleep(10000);
  REQUIRE(fs::exists(runs[0] / "snapshot_000.hdf5"));
  // A second executor: refused at once, one line naming the first.
  const auto second = run_gcstream("suite run " + suite.string() + " --jobs 2");
  CHECK(second.status == 73);
  CHECK_THAT(second.err, Catch::Contains("in use by gcstream suite run (pid " + std::to_string(first)));
  CHECK(lines(second.err) == 1);
  // A run started by hand into a run the executor is running: refused, the run untouched.
  const auto by_hand = run_gcstream("run " + (runs[0] / "config.yaml").string() + " --out " + runs[0].string() +
                                    " -P Output:overwrite=true --no-plot");
  CHECK(by_hand.status == 73);
  CHECK_THAT(by_hand.err, Catch::Contains("in use by gcstream run"));
  int rc = 0;
  ::waitpid(first, &rc, 0);
  REQUIRE(WIFEXITED(rc));
  CHECK(WEXITSTATUS(rc) == 0);
  // Each run started once and finished once: one attempt, one "done:" in its log.
  for (const auto& r : runs) {
    INFO(r);
    const std::string attempts = read_text(r / "attempts.log");
    CHECK(count(attempts, " exit=") == 1);
    CHECK(count(attempts, " exit=0 ") == 1);
    CHECK(count(read_text(r / "run.out"), "\ndone: ") + (read_text(r / "run.out").rfind("done: ", 0) == 0) == 1);
    CHECK(!fs::exists(r / "lease.json"));
  }
  for (const auto& [name, rec] : by_name(status_json(suite))) CHECK(rec["state"] == "done");
  fs::remove_all(root);
}

TEST_CASE("A local suite run beside PENDING Slurm tasks of the same suite starts none of them") {
  const fs::path root = plan_two_runs("beside-slurm"), suite = root / "suite";
  {
  // (In a block: the cluster stops, by the pids in its directory, before that is removed.)
  TestCluster cluster(root / "cluster");
  // Held in the queue: PENDING until released.
  const auto sub = run_gcstream("suite submit " + suite.string() + " --scheduler slurm --sbatch-arg=--hold");
  REQUIRE(sub.status == 0);
  const std::string job = sub.out.substr(sub.out.find("job ") + 4, sub.out.find(':') - sub.out.find("job ") - 4);
  const auto local = run_gcstream("suite run " + suite.string() + " --jobs 2");
  INFO(local.out << local.err);
  CHECK(local.status == 0);
  CHECK(count(local.out, "held by Slurm task " + job + "_") == 2);
  CHECK_THAT(local.out, Catch::Contains("0 started"));
  for (const auto& r : run_dirs(suite)) {
    CHECK(!fs::exists(r / "run.out"));
    CHECK(!fs::exists(r / "status.json"));
  }
  for (const auto& [name, rec] : by_name(status_json(suite))) {
    CHECK(rec["state"] == "pending");
    CHECK_THAT(rec["detail"].get<std::string>(), Catch::Contains("PENDING"));
  }
  CHECK(std::system(("scancel " + job).c_str()) == 0);
  }
  fs::remove_all(root);
}

TEST_CASE("A running run on another host that stopped beating is stale: status shows it, run and submit leave it, reset frees it") {
  const fs::path root = plan_two_runs("stale"), suite = root / "suite";
  const auto runs = run_dirs(suite);
  const fs::path stale = runs[0];
  const std::string name = stale.filename();
  std::ofstream(stale / "status.json") << R"({"state": "running", "t_gyr": 0.4, "t_end_gyr": 1.5, "wall_s": 50, "pid": 4242, )"
                                          R"("hostname": "node-elsewhere", "updated_utc": "2026-12-17T15:15:47Z", "restartable": true})";
  std::ofstream(stale / "checkpoint.h5") << "";
  std::ofstream(stale / "lease.json") << foreign_lease(3600);
  auto rec = by_name(status_json(suite))[name];
  CHECK(rec["state"] == "stale");
  CHECK_THAT(rec["detail"].get<std::string>(), Catch::Contains("node-elsewhere") && Catch::Contains("suite reset"));
  const auto table = run_gcstream("suite status " + suite.string());
  CHECK_THAT(table.out, Catch::Contains("1 stale"));
  const auto dry = run_gcstream("suite submit " + suite.string() + " --scheduler slurm --dry-run");
  CHECK(dry.status == 0);
  CHECK_THAT(dry.out, Catch::Contains("1 stale runs left out") && Catch::Contains(name));
  CHECK(read_text(suite / "slurm" / "tasks-1.txt") == runs[1].filename().string() + "\n");

  // Still beating: reset refuses.
  std::ofstream(stale / "lease.json") << foreign_lease(5);
  const auto live = run_gcstream("suite reset " + suite.string() + " " + name);
  CHECK(live.status == 1);
  CHECK_THAT(live.out, Catch::Contains("running") && Catch::Contains("node-elsewhere"));
  // Silent for an hour: reset makes it restartable from its checkpoint.
  std::ofstream(stale / "lease.json") << foreign_lease(3600);
  const auto reset = run_gcstream("suite reset " + suite.string() + " " + name + " nosuch");
  CHECK(reset.status == 1);  // (nosuch: no such run)
  CHECK_THAT(reset.out, Catch::Contains(name + ": reset: restartable from its checkpoint") && Catch::Contains("no run nosuch"));
  CHECK(!fs::exists(stale / "lease.json"));
  rec = by_name(status_json(suite))[name];
  CHECK(rec["state"] == "interrupted");
  CHECK(rec["reason"] == "reset");
  fs::remove_all(root);
}
