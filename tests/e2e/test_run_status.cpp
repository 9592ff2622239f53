// The run directory's status.json, the exit statuses of `gcstream run` (0 done, 1
// failed, 75 interrupted with a checkpoint) and the two clean stops that batch systems
// need: a file named `stop` in the run directory and the wall-clock limit
// Output:max_run_time.
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

struct Dir {
  fs::path path;
  explicit Dir(const std::string& name)
      : path(fs::temp_directory_path() / ("gcstream-status-" + name + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Dir() { fs::remove_all(path); }
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

nlohmann::json status_of(const fs::path& run) { return nlohmann::json::parse(read_text(run / "status.json")); }

// `gcstream ARGS`, output to LOG; the exit status.
int run(const std::string& args, const fs::path& log) {
  const int rc = std::system((std::string(GCSTREAM_EXE) + " " + args + " > " + log.string() + " 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// 2500 stars with fixed steps of 0.5 Myr and direct gravity: ~10 ms a step on two cores,
// so that a stop after the first snapshot comes well before t_end = 1 Gyr.
const std::string long_run = " -P Cluster:particle_mass=20 -P Integration:dt_max=0.5 -P Integration:t_end=1"
                             " -P Output:snapshot_interval=0.5 -P Output:diagnostics_interval=50 --no-plot";

void check_status_keys(const nlohmann::json& s) {
  for (const char* key : {"state", "t_gyr", "t_end_gyr", "wall_s", "step", "pid", "hostname", "updated_utc", "reason",
                          "error", "restartable"})
    CHECK(s.contains(key));
  const std::string utc = s.value("updated_utc", "");
  CHECK(utc.size() == 20);  // 2026-12-17T10:05:00Z
  CHECK(utc.find('T') == 10);
  CHECK(utc.back() == 'Z');
}

}  // namespace

TEST_CASE("a stop file stops the run with a checkpoint and exit 75, and is removed so the restart goes on",
          "[e2e][restart][status]") {
  const Dir d("stopfile");
  const fs::path out = d.path / "run";
  // Start, wait for the first snapshot, then create RUN_DIR/stop.
  const std::string cmd = "(" + std::string(GCSTREAM_EXE) + " run" + long_run + " --out " + out.string() + " > " +
                          (d.path / "a.log").string() + " 2>&1 & pid=$!; while [ ! -e " +
                          (out / "snapshot_000.hdf5").string() + " ] && kill -0 $pid 2>/dev/null; do sleep 0.05; done; " +
                          "touch " + (out / "stop").string() + "; wait $pid)";
  const int rc = std::system(cmd.c_str());
  const std::string log = read_text(d.path / "a.log");
  INFO(log);
  REQUIRE(WIFEXITED(rc));
  CHECK(WEXITSTATUS(rc) == 75);
  CHECK(log.find("stopped at t =") != std::string::npos);
  CHECK(log.find("the stop file") != std::string::npos);
  CHECK(!fs::exists(out / "stop"));
  REQUIRE(fs::exists(out / "checkpoint.h5"));
  const auto s = status_of(out);
  check_status_keys(s);
  CHECK(s["state"] == "interrupted");
  CHECK(s["reason"] == "stop_file");
  CHECK(s["restartable"] == true);
  CHECK(s["error"] == "");
  CHECK(s["pid"].get<long>() > 0);
  CHECK(s["t_gyr"].get<double>() < 1.0);
  CHECK(s["t_end_gyr"].get<double>() == Approx(1.0));
  const double wall_first = s["wall_s"].get<double>();
  CHECK(wall_first > 0);

  // The restart does not stop at once: it reaches t_end, and wall_s adds both invocations.
  REQUIRE(run("run --restart " + out.string(), d.path / "b.log") == 0);
  const auto done = status_of(out);
  check_status_keys(done);
  CHECK(done["state"] == "done");
  CHECK(done["reason"] == "");
  CHECK(done["t_gyr"].get<double>() == Approx(1.0));
  CHECK(done["wall_s"].get<double>() > wall_first);
  CHECK(done["step"] == 2000);
}

TEST_CASE("SIGTERM while the run is still starting (device, initial conditions) stops it with a checkpoint and exit 75",
          "[e2e][restart][status]") {
  // A batch system may stop a job at any moment: the signal is held from the start, the
  // set-up finishes, and the run stops cleanly at its first step (it was killed before).
  // The signal goes as soon as the process catches SIGTERM (SigCgt bit 15 in
  // /proc/PID/status), early in main: a fixed delay raced the process's own start on a
  // loaded machine.
  const Dir d("early-term");
  const fs::path out = d.path / "run";
  const std::string cmd = "(" + std::string(GCSTREAM_EXE) + " run" + long_run + " -P Integration:t_end=0.1 --out " +
                          out.string() + " > " + (d.path / "a.log").string() +
                          " 2>&1 & pid=$!; for i in $(seq 2000); do"
                          " m=$(awk '/^SigCgt/ {print $2}' /proc/$pid/status 2>/dev/null);"
                          " [ -n \"$m\" ] && [ $(( 0x$m & 0x4000 )) -ne 0 ] && break; sleep 0.005; done;"
                          " kill -TERM $pid; wait $pid)";
  const int rc = std::system(cmd.c_str());
  INFO(read_text(d.path / "a.log"));
  REQUIRE(WIFEXITED(rc));
  CHECK(WEXITSTATUS(rc) == 75);
  const auto s = status_of(out);
  CHECK(s["state"] == "interrupted");
  CHECK(s["reason"] == "signal");
  CHECK(s["restartable"] == true);
  CHECK(s["step"].get<long>() <= 1);
  REQUIRE(run("run --restart " + out.string(), d.path / "b.log") == 0);
  CHECK(status_of(out)["state"] == "done");
}

TEST_CASE("Output:max_run_time stops the run with a checkpoint and exit 75", "[e2e][restart][status]") {
  const Dir d("maxtime");
  const fs::path out = d.path / "run";
  // 0.0003 h = 1.08 s of stepping, far less than the run needs.
  const int rc = run("run" + long_run + " -P Output:max_run_time=0.0003 --out " + out.string(), d.path / "a.log");
  INFO(read_text(d.path / "a.log"));
  CHECK(rc == 75);
  REQUIRE(fs::exists(out / "checkpoint.h5"));
  const auto s = status_of(out);
  CHECK(s["state"] == "interrupted");
  CHECK(s["reason"] == "max_run_time");
  CHECK(s["restartable"] == true);
  CHECK(s["t_gyr"].get<double>() > 0);
  CHECK(s["t_gyr"].get<double>() < 1.0);
  CHECK(read_text(out / "used_parameters.yaml").find("max_run_time: 0.0003") != std::string::npos);
}

TEST_CASE("a restart of a finished run says so, exits 0 and changes nothing", "[e2e][restart][status]") {
  const Dir d("done");
  const fs::path out = d.path / "run";
  REQUIRE(run("run -P Integration:t_end=0.01 -P Output:snapshot_interval=0.01 --no-plot --out " + out.string(),
              d.path / "a.log") == 0);
  CHECK(status_of(out)["state"] == "done");
  std::map<std::string, std::string> before;
  for (const auto& e : fs::directory_iterator(out)) before[e.path().filename().string()] = read_text(e.path());
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // a rewrite would show a new updated_utc
  REQUIRE(run("run --restart " + out.string(), d.path / "b.log") == 0);
  const std::string log = read_text(d.path / "b.log");
  INFO(log);
  CHECK(log.find("is done") != std::string::npos);
  CHECK(log.find("Integration:t_end") != std::string::npos);
  std::map<std::string, std::string> after;
  for (const auto& e : fs::directory_iterator(out)) after[e.path().filename().string()] = read_text(e.path());
  CHECK(after == before);
}

TEST_CASE("a run that fails after taking its directory records the error in status.json and exits 1",
          "[e2e][status]") {
  const Dir d("failed");
  const fs::path out = d.path / "run";
  const fs::path missing = d.path / "no-such-ics.hdf5";
  const int rc = run("run -P InitialConditions:file=" + missing.string() + " --no-plot --out " + out.string(),
                     d.path / "a.log");
  const std::string log = read_text(d.path / "a.log");
  INFO(log);
  CHECK(rc == 1);
  REQUIRE(fs::exists(out / "status.json"));
  const auto s = status_of(out);
  check_status_keys(s);
  CHECK(s["state"] == "failed");
  CHECK(s["restartable"] == false);
  const std::string error = s["error"];
  CHECK(error.find("no-such-ics.hdf5") != std::string::npos);
  CHECK(error.find('\n') == std::string::npos);
  // Failing before the directory exists leaves none behind.
  const fs::path never = d.path / "never";
  CHECK(run("run --device no-such-device --out " + never.string(), d.path / "b.log") == 1);
  CHECK(!fs::exists(never));
}
