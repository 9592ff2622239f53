// Where a suite's run stands (suite/run_state.h), read from its directory.
#include <catch2/catch.hpp>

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
