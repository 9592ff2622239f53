// The smoke suite end to end: through a real single-node Slurm (tools/slurm-test-cluster)
// with one run given a bad value and tasks signalled before their one-minute limit
// (requeued, continued from their checkpoints), and through `suite run --jobs 2`
// stopped by SIGTERM and called again. Both give bitwise the same final states; collect
// gives the numbers of gcstream analyze; population fits the collected table.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <set>
#include <thread>

#include "e2e/suite_support.h"
#include "io/snapshot.h"

namespace {

const std::string kBadRun = "SCo_rp0.5_vt10.8";

// The last snapshot of a run directory.
fs::path final_snapshot(const fs::path& run_dir) {
  fs::path last;
  for (const auto& e : fs::directory_iterator(run_dir))
    if (std::regex_match(e.path().filename().string(), std::regex("snapshot_[0-9]+\\.hdf5")) && e.path() > last) last = e.path();
  return last;
}

// Bitwise equal particle datasets (positions, velocities, masses, ids) and time.
bool same_state(const fs::path& a, const fs::path& b) {
  const auto x = gcstream::io::read_snapshot(a.string()), y = gcstream::io::read_snapshot(b.string());
  if (x.time != y.time || x.ids != y.ids || x.particles.size() != y.particles.size()) return false;
  for (std::size_t i = 0; i < x.particles.size(); ++i) {
    const auto &p = x.particles.pos[i], &q = y.particles.pos[i], &u = x.particles.vel[i], &v = y.particles.vel[i];
    if (p.x != q.x || p.y != q.y || p.z != q.z || u.x != v.x || u.y != v.y || u.z != v.z ||
        x.particles.mass[i] != y.particles.mass[i])
      return false;
  }
  return true;
}


double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Seconds since a file was last written (the controller's pid file: its start).
double seconds_since_file(const fs::path& p) {
  return std::chrono::duration<double>(fs::file_time_type::clock::now() - fs::last_write_time(p)).count();
}

// Polls suite status until every run is done or failed.
nlohmann::json wait_until_settled(const fs::path& dir, double timeout_s) {
  const auto t0 = std::chrono::steady_clock::now();
  for (;;) {
    const auto records = status_json(dir);
    bool settled = true;
    for (const auto& r : records) settled = settled && (r["state"] == "done" || r["state"] == "failed");
    if (settled) return records;
    if (seconds_since(t0) > timeout_s) {
      FAIL("the suite did not finish within " << timeout_s << " s: " << records.dump());
    }
    std::this_thread::sleep_for(std::chrono::seconds(2));
  }
}

std::string replace_once(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  REQUIRE(p != std::string::npos);
  return s.replace(p, from.size(), to);
}

}  // namespace

TEST_CASE("The smoke suite through Slurm and through suite run --jobs 2 gives the same final states") {
  const fs::path root = fresh_dir("smoke");
  const fs::path via_slurm = root / "via-slurm", via_local = root / "via-local";
  fs::create_directories(root);
  for (const auto& d : {via_slurm, via_local}) {
    REQUIRE(run_gcstream("suite plan " + kSource + "/examples/suites/smoke.yaml --out " + d.string()).status == 0);
    // Runs of 6 Gyr, twice smoke.yaml's, in both suites: a task must still be running at
    // slurmctld's time-limit check below (3 Gyr runs of ~7 s on PoCL with the cores free
    // ended just before it).
    for (const auto& e : fs::directory_iterator(d / "runs")) {
      const fs::path cfg = e.path() / "config.yaml";
      std::ofstream(cfg.string() + ".new") << replace_once(read_text(cfg), "  t_end: 3 ", "  t_end: 6 ");
      fs::rename(cfg.string() + ".new", cfg);
    }
  }
  // One run of the Slurm suite gets a bad value.
  const fs::path bad_cfg = via_slurm / "runs" / kBadRun / "config.yaml";
  std::ofstream(bad_cfg.string() + ".new") << replace_once(read_text(bad_cfg), "  W0: 2.5", "  W0: -1");
  fs::rename(bad_cfg.string() + ".new", bad_cfg);

  double slurm_s = 0, local_s = 0;
  {
    TestCluster cluster(root / "cluster");
    // sbatch refusing the job: one line, nothing recorded.
    const std::string manifest = read_text(via_slurm / "manifest.json");
    const auto refused = run_gcstream("suite submit " + via_slurm.string() + " --scheduler slurm --partition nosuch");
    CHECK(refused.status == 1);
    CHECK_THAT(refused.err, Catch::Contains("sbatch refused the job") && Catch::Contains("artition"));
    CHECK(lines(refused.err) == 1);
    CHECK(read_text(via_slurm / "manifest.json") == manifest);

    // suite run --jobs 2, stopped by SIGTERM once the first run finished, then called again.
    const auto local_t0 = std::chrono::steady_clock::now();
    std::fflush(stdout);  // the child must not write this process's buffered output again
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      const std::string log = (root / "local-1.log").string();
      std::freopen(log.c_str(), "w", stdout);
      ::execl(GCSTREAM_EXE, GCSTREAM_EXE, "suite", "run", via_local.c_str(), "--jobs", "2", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    bool first_done = false;
    while (!first_done && seconds_since(local_t0) < 120) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      for (const auto& e : fs::directory_iterator(via_local / "runs")) first_done = first_done || fs::exists(e.path() / "attempts.log");
    }
    REQUIRE(first_done);
    // The runs going on are past their set-up: gcstream run takes over SIGTERM just before
    // it writes its first snapshot.
    for (bool set_up = false; !set_up && seconds_since(local_t0) < 120;) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      set_up = true;
      for (const auto& e : fs::directory_iterator(via_local / "runs"))
        if (fs::exists(e.path() / "run.out") && !fs::exists(e.path() / "attempts.log"))
          set_up = set_up && fs::exists(e.path() / "snapshot_000.hdf5");
    }
    ::kill(pid, SIGTERM);
    int status = 0;
    ::waitpid(pid, &status, 0);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 75);
    int interrupted = 0;
    for (const auto& [name, r] : by_name(status_json(via_local))) interrupted += r["state"] == "interrupted";
    CHECK(interrupted >= 1);
    const auto rest = run_gcstream("suite run " + via_local.string() + " --jobs 2");
    local_s = seconds_since(local_t0);
    CHECK(rest.status == 0);
    CHECK_THAT(rest.out, Catch::Contains("restarting from its checkpoint"));
    for (const auto& [name, r] : by_name(status_json(via_local))) CHECK(r["state"] == "done");
    std::printf("smoke suite through suite run --jobs 2: %.1f s for 8 runs (%d interrupted by SIGTERM and continued)\n",
                local_s, interrupted);

    // One-minute tasks, TERM 59 s before the limit: a task running at one of
    // slurmctld's time-limit checks (every 30 s from its start) is told to stop; it
    // checkpoints, is requeued and continues. Submitted 22 s after a check, so that the
    // first two tasks (they start ~2 s later) are ~6 s into their runs at the next: past
    // their set-up, and short of their end (~14 s on PoCL, ~7 s on Intel's runtime).
    const double phase = std::fmod(seconds_since_file(cluster.dir / "run" / "slurmctld.pid"), 30.0);
    std::this_thread::sleep_for(std::chrono::duration<double>(std::fmod(22.0 - phase + 30.0, 30.0)));
    const auto t0 = std::chrono::steady_clock::now();
    const auto sub = run_gcstream("suite submit " + via_slurm.string() +
                                  " --scheduler slurm --time 00:01:00 --signal-seconds 59 --max-parallel 2");
    REQUIRE(sub.status == 0);
    CHECK_THAT(sub.out, Catch::Contains("8 array tasks"));
    const auto again = run_gcstream("suite submit " + via_slurm.string() + " --scheduler slurm --time 00:01:00");
    CHECK(again.status == 0);
    CHECK_THAT(again.out, Catch::Contains("nothing to submit"));
    const auto records = by_name(wait_until_settled(via_slurm, 300));
    slurm_s = seconds_since(t0);
    for (const auto& [name, r] : records) {
      INFO(name << ": " << r.dump());
      if (name == kBadRun) {
        CHECK(r["state"] == "failed");
        CHECK_THAT(r["error"].get<std::string>(), Catch::Contains("Cluster:W0"));
      } else {
        CHECK(r["state"] == "done");
        CHECK(r["model"].is_string());
        CHECK(r["Cluster:v_t"].get<double>() == r["v_t"].get<double>());
      }
    }
    // At least one task stopped with a checkpoint (exit 75), was requeued and finished.
    int requeued = 0;
    for (const auto& [name, r] : records) {
      const std::string attempts = read_text(via_slurm / "runs" / name / "attempts.log");
      if (attempts.find("executor=slurm") != std::string::npos && attempts.find(" exit=75 ") != std::string::npos &&
          r["state"] == "done")
        ++requeued;
    }
    CHECK(requeued >= 1);
    const auto table = run_gcstream("suite status " + via_slurm.string());
    CHECK_THAT(table.out, Catch::Contains("7 done") && Catch::Contains("1 failed"));
    std::printf("smoke suite through Slurm: %.1f s for 8 tasks (%d requeued)\n", slurm_s, requeued);
  }

  // collect: the numbers of gcstream analyze on each final snapshot.
  const auto collected = run_gcstream("suite collect " + via_slurm.string() + " --segment-deg 5,10 --json -");
  REQUIRE(collected.status == 0);
  int streams = 0;
  for (const auto& rec : nlohmann::json::parse(collected.out)) {
    const std::string name = rec["name"];
    INFO(name);
    if (name == kBadRun) {
      CHECK_THAT(rec["reason"].get<std::string>(), Catch::Contains("not finished (failed)"));
      continue;
    }
    const auto snap = final_snapshot(via_slurm / "runs" / name);
    const auto analyzed = run_gcstream("analyze " + snap.string() + " --segment-deg 5,10 --json -");
    REQUIRE(analyzed.status == 0);
    const auto s = nlohmann::json::parse(analyzed.out)["snapshots"][0];
    CHECK(rec["n_stream"] == s["n_stream"]);
    CHECK(rec["status"] == s["status"]);
    if (s["status"] != "ok") continue;
    ++streams;
    for (int k = 0; k < 2; ++k)
      for (const char* key : {"w_pc", "w_pc_err", "sigma_lz", "sigma_lz_err", "sigma_vlos", "sigma_vlos_err"})
        CHECK(rec["statistics"][k][key] == s["statistics"][k][key]);
  }
  CHECK(streams >= 6);
  const std::string csv = read_text(via_slurm / "results.csv");
  CHECK(csv.rfind("name,model,r_p,v_t,f_gc,n_stream,w_pc,w_pc_err,sigma_lz,sigma_lz_err,sigma_vlos,sigma_vlos_err,w_pc_10deg,", 0) == 0);
  // A second collect analyzes nothing new.
  const auto recollect = run_gcstream("suite collect " + via_slurm.string() + " --segment-deg 5,10");
  CHECK_THAT(recollect.out, Catch::Contains("0 analyzed, 7 from the cache"));

  // Bitwise the same final states.
  for (const auto& e : fs::directory_iterator(via_local / "runs")) {
    const std::string name = e.path().filename();
    if (name == kBadRun) continue;
    INFO(name);
    CHECK(same_state(final_snapshot(via_slurm / "runs" / name), final_snapshot(e.path())));
  }

  // gcstream population on the collected suite: the table and the figure.
  REQUIRE(run_gcstream("suite collect " + via_local.string()).status == 0);
  const auto pop = run_gcstream("population " + via_local.string() + " --plot " + (root / "figures").string() + " --json -");
  REQUIRE(pop.status == 0);
  std::set<std::string> groups;
  for (const auto& r : nlohmann::json::parse(pop.out)) groups.insert(r["group"].get<std::string>());
  CHECK(groups == std::set<std::string>{"SCu", "SCo"});
  CHECK(fs::file_size(root / "figures" / "population_comparison.png") > 1000);
  fs::remove_all(root);
}
