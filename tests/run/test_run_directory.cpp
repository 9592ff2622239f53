// The run directory's names and atomic writes, status.json's keys, and the stop
// conditions (stop file, wall-clock limit) without running a simulation.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "config/run_config.h"
#include "io/atomic_file.h"
#include "io/run_directory.h"
#include "run/checkpoint_policy.h"
#include "run/run_status.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;
using namespace gcstream;

namespace {

struct TempDir : test::TempDir {
  TempDir() : test::TempDir("rundir") {}
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += !e.path().empty();
  return n;
}

}  // namespace

TEST_CASE("a run directory names its files and lists its snapshots in order", "[run][rundir]") {
  TempDir t;
  const io::RunDirectory d(t.path.string());
  CHECK(d.snapshot(7) == (t.path / "snapshot_007.hdf5").string());
  CHECK(d.snapshot(1234) == (t.path / "snapshot_1234.hdf5").string());
  CHECK(fs::path(d.diagnostics()).filename() == "diagnostics.csv");
  CHECK(fs::path(d.checkpoint()).filename() == "checkpoint.h5");
  CHECK(fs::path(d.previous_checkpoint()).filename() == "checkpoint.prev.h5");
  CHECK(fs::path(d.used_parameters()).filename() == "used_parameters.yaml");
  CHECK(fs::path(d.status()).filename() == "status.json");
  CHECK(fs::path(d.stop_file()).filename() == "stop");
  CHECK(fs::path(d.figures()).filename() == "figures");

  CHECK_THROWS_WITH(d.snapshots(), Catch::Contains("no snapshot_NNN.hdf5"));
  for (std::size_t k : {2, 0, 10, 1}) d.write_text(d.snapshot(k), "x");
  d.write_text((t.path / "snapshot_notes.txt").string(), "not a snapshot");
  const auto snaps = d.snapshots();
  REQUIRE(snaps.size() == 4);
  CHECK(snaps.front() == d.snapshot(0));
  CHECK(snaps[2] == d.snapshot(2));
  CHECK(snaps.back() == d.snapshot(10));
  CHECK_THROWS_WITH(io::RunDirectory("/nonexistent-run").snapshots(), Catch::Contains("not a run directory"));
  CHECK(!d.has_checkpoint());
  d.write_text(d.previous_checkpoint(), "x");
  CHECK(d.has_checkpoint());
}

TEST_CASE("1002 snapshots are listed by number: snapshot_1001 is the last, not snapshot_999", "[run][rundir]") {
  TempDir t;
  const io::RunDirectory d(t.path.string());
  for (std::size_t k = 0; k < 1002; ++k) std::ofstream(d.snapshot(k)) << "";
  const auto snaps = d.snapshots();
  REQUIRE(snaps.size() == 1002);
  CHECK(snaps.back() == d.snapshot(1001));
  CHECK(snaps[999] == d.snapshot(999));
  CHECK(snaps[1000] == d.snapshot(1000));
  CHECK(io::snapshot_number("snapshot_1001.hdf5") == 1001ULL);
  CHECK(!io::snapshot_number("snapshot_x1.hdf5"));
  CHECK(!io::snapshot_number("snapshot_.hdf5"));
}

TEST_CASE("a new run refuses a directory that holds one, unless overwrite", "[run][rundir]") {
  TempDir t;
  const io::RunDirectory fresh((t.path / "a" / "b").string());
  fresh.prepare_new(false);
  CHECK(fs::is_directory(t.path / "a" / "b"));
  fresh.write_text(fresh.used_parameters(), "Seed:\n  value: 1\n");
  CHECK_THROWS_WITH(fresh.prepare_new(false), Catch::Contains("already holds a run") && Catch::Contains("--restart"));
  CHECK_NOTHROW(fresh.prepare_new(true));
  CHECK(read_text(fresh.used_parameters()) == "Seed:\n  value: 1\n");  // overwrite keeps the files
  std::ofstream(t.path / "file") << "x";
  CHECK_THROWS_WITH(io::RunDirectory((t.path / "file").string()).prepare_new(true), Catch::Contains("not a directory"));
}

TEST_CASE("the atomic writer replaces whole files and leaves no temporary behind", "[run][rundir]") {
  TempDir t;
  const std::string f = (t.path / "x.txt").string();
  io::write_text_file(f, "first");
  io::write_text_file(f, "second");
  CHECK(read_text(f) == "second");
  CHECK(entries(t.path) == 1);
  // Into a directory that is missing: one line naming the file, nothing created.
  CHECK_THROWS_WITH(io::write_text_file((t.path / "no" / "y.txt").string(), "z"),
                    Catch::Contains("y.txt") && Catch::Contains("does not exist") && !Catch::Contains("\n"));
  // Over a directory: refused, the directory and the old file as they were.
  fs::create_directories(t.path / "d");
  CHECK_THROWS_WITH(io::write_text_file((t.path / "d").string(), "z"), Catch::Contains("is a directory"));
  CHECK(entries(t.path) == 2);
  CHECK(read_text(f) == "second");
}

TEST_CASE("status.json has the contract's keys and words", "[run][rundir][status]") {
  TempDir t;
  const io::RunDirectory d(t.path.string());
  run::RunStatus s;
  s.state = "interrupted";
  s.t_gyr = 1.25;
  s.t_end_gyr = 8;
  s.wall_s = 12.5;
  s.step = 1278;
  s.reason = run::reason_word(run::StopReason::max_run_time);
  s.restartable = true;
  run::write_status(d, s);
  const auto j = nlohmann::json::parse(read_text(d.status()));
  CHECK(j.size() == 11);
  CHECK(j["state"] == "interrupted");
  CHECK(j["t_gyr"] == 1.25);
  CHECK(j["t_end_gyr"] == 8.0);
  CHECK(j["wall_s"] == 12.5);
  CHECK(j["step"] == 1278);
  CHECK(j["pid"] == static_cast<long>(::getpid()));
  CHECK(!j["hostname"].get<std::string>().empty());
  CHECK(j["updated_utc"].get<std::string>().size() == 20);
  CHECK(j["reason"] == "max_run_time");
  CHECK(j["error"] == "");
  CHECK(j["restartable"] == true);
  CHECK(run::previous_wall_seconds(d) == 12.5);
  CHECK(run::previous_wall_seconds(io::RunDirectory((t.path / "none").string())) == 0);
  CHECK(std::string(run::reason_word(run::StopReason::signal)) == "signal");
  CHECK(std::string(run::reason_word(run::StopReason::stop_file)) == "stop_file");
  CHECK(std::string(run::reason_word(run::StopReason::none)).empty());
}

TEST_CASE("stop conditions: the stop file is taken once, max_run_time counts from the start", "[run][rundir]") {
  TempDir t;
  const io::RunDirectory d(t.path.string());
  const auto policy = run::CheckpointPolicy::from_config(
      config::RunConfig::from_yaml("Output:\n  checkpoint_interval: 0.5\n  max_run_time: 0.0002\n", "t.yaml"));
  CHECK(policy.interval_s == 30);
  CHECK(policy.max_run_time_hours == 0.0002);
  run::StopConditions stops(d, policy);
  CHECK(stops.check() == run::StopReason::none);
  CHECK(!stops.checkpoint_due());
  std::ofstream(d.stop_file()) << "";
  CHECK(stops.check() == run::StopReason::stop_file);
  CHECK(!fs::exists(d.stop_file()));
  CHECK(stops.check() == run::StopReason::none);
  ::usleep(800000);  // past 0.0002 h = 0.72 s
  CHECK(stops.check() == run::StopReason::max_run_time);
  // No limit by default.
  CHECK(run::CheckpointPolicy::from_config(config::RunConfig()).max_run_time_hours == 0);
}
