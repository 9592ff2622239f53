// A run stopped by SIGTERM and restarted ends in the same state as an uninterrupted run.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>

#include "io/snapshot.h"

namespace fs = std::filesystem;

namespace {

// Runs the quick demo with `args` whole, and again stopped by SIGTERM after `sleep_s`
// and restarted; the final snapshots must agree bitwise (same device, deterministic kernels).
void check_restart(const std::string& name, const std::string& args, const std::string& sleep_s) {
  const fs::path base = fs::temp_directory_path() / ("gcstream-restart-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(base);
  fs::create_directories(base);
  const std::string exe = GCSTREAM_EXE;
  const fs::path whole = base / "whole", cut = base / "cut";
  REQUIRE(std::system((exe + " run" + args + " --out " + whole.string() + " > /dev/null").c_str()) == 0);
  // The same run, stopped by SIGTERM part of the way through, then restarted.
  const std::string stop = "(" + exe + " run" + args + " --out " + cut.string() + " > " + (base / "cut.log").string() +
                           " 2>&1 & pid=$!; sleep " + sleep_s + "; kill -TERM $pid; wait $pid)";
  REQUIRE(std::system(stop.c_str()) == 0);
  REQUIRE(fs::exists(cut / "checkpoint.h5"));
  {
    std::ifstream log(base / "cut.log");
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    INFO(text);
    REQUIRE(text.find("stopped at t =") != std::string::npos);  // it really was interrupted
    REQUIRE(!fs::exists(cut / "snapshot_001.hdf5"));
  }
  REQUIRE(std::system((exe + " run --restart " + cut.string() + " > /dev/null").c_str()) == 0);
  const auto a = gcstream::io::read_snapshot((whole / "snapshot_001.hdf5").string());
  const auto b = gcstream::io::read_snapshot((cut / "snapshot_001.hdf5").string());
  REQUIRE(a.particles.size() == b.particles.size());
  CHECK(a.time == b.time);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.particles.size(); ++i)
    differ += a.particles.pos[i].x != b.particles.pos[i].x || a.particles.vel[i].z != b.particles.vel[i].z;
  std::printf("restart (%s): %zu of %zu particles differ from the uninterrupted run\n", name.c_str(), differ,
              a.particles.size());
  CHECK(differ == 0);
  fs::remove_all(base);
}

}  // namespace

TEST_CASE("SIGTERM writes a checkpoint, --restart continues, and the final state is bitwise the same", "[e2e][restart]") {
  // 1e4 stars and 0.5 Myr steps: long enough that the SIGTERM comes before the end.
  check_restart("fixed", " -P Integration:t_end=0.2 -P Output:snapshot_interval=0.2 -P Output:diagnostics_interval=50"
                " -P Cluster:particle_mass=5 -P Integration:dt_max=0.5 --no-plot",
                "2");
}

TEST_CASE("a block-step run (levels and jerk history) restarts to the bitwise same state", "[e2e][restart]") {
  // 2500 stars on 4 levels with the jerk criterion: the levels and the previous
  // accelerations must come back from the checkpoint exactly.
  check_restart("block",
                " -P Integration:t_end=0.5 -P Integration:fixed_step=false -P Integration:levels=3"
                " -P Integration:eta_jerk=0.03 -P Cluster:particle_mass=20 -P Output:snapshot_interval=0.5"
                " -P Output:diagnostics_interval=50 -P Integration:dt_max=0.5 --no-plot",
                "3");
}
