// suite collect takes only runs that reached their end (suite/run_completion.h): the last
// snapshot by number, at the t_end of the run's current configuration.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "config/run_config.h"
#include "io/run_directory.h"
#include "io/snapshot.h"
#include "suite/run_completion.h"
#include "support/temp_dir.h"
#include "units.h"

using namespace gcstream;

namespace {

// A small snapshot (two stars) at t_gyr.
void write_snapshot_at(const std::string& path, double t_gyr) {
  io::Snapshot s;
  s.time = t_gyr / units::time_unit_gyr;
  s.particles.pos = {{1, 0, 0}, {0, 1, 0}};
  s.particles.vel = {{0, 0, 0}, {0, 0, 0}};
  s.particles.mass = {10, 10};
  s.particles.softening = {0.001, 0.001};
  s.ids = {0, 1};
  s.components = {io::Component::cluster, io::Component::cluster};
  io::write_snapshot(path, s);
}

void write_config(const std::string& path, double t_end) {
  auto cfg = config::RunConfig::quick_demo();
  cfg.apply_override("Integration:t_end=" + std::to_string(t_end));
  std::ofstream(path) << cfg.to_yaml(false);
}

}  // namespace

TEST_CASE("A run is complete when its last snapshot by number is at t_end: 1002 snapshots, the last is 1001", "[suite]") {
  const test::TempDir d("completion");
  const io::RunDirectory rd(d.path.string());
  write_config((d.path / "config.yaml").string(), 0.4);
  write_config(rd.used_parameters(), 0.4);
  // Names only for most (the check reads the last); snapshot_999 would be the last as text.
  for (std::size_t k = 0; k < 1002; ++k) std::ofstream(rd.snapshot(k)) << "";
  write_snapshot_at(rd.snapshot(999), 0.39);
  write_snapshot_at(rd.snapshot(1001), 0.4);
  auto c = suite::verify_completion(d.path.string());
  CHECK(c.complete);
  CHECK(std::filesystem::path(c.last_snapshot).filename() == "snapshot_1001.hdf5");
  CHECK(c.t_snapshot_gyr == Approx(0.4));

  // Interrupted at 0.14 of 0.4 Gyr (whatever its status said): incomplete, and why.
  write_snapshot_at(rd.snapshot(1001), 0.14);
  c = suite::verify_completion(d.path.string());
  CHECK(!c.complete);
  CHECK_THAT(c.reason, Catch::Contains("snapshot_1001.hdf5") && Catch::Contains("0.14") && Catch::Contains("0.4"));

  // A restart raised t_end to 0.6 (used_parameters.yaml): 0.4 is no longer the end.
  write_snapshot_at(rd.snapshot(1001), 0.4);
  write_config(rd.used_parameters(), 0.6);
  CHECK(!suite::verify_completion(d.path.string()).complete);
  write_snapshot_at(rd.snapshot(1001), 0.6);
  CHECK(suite::verify_completion(d.path.string()).complete);
  // The planned config asks for more than the run was run to: incomplete.
  write_config((d.path / "config.yaml").string(), 1.0);
  CHECK(!suite::verify_completion(d.path.string()).complete);

  // Configs this build cannot read (a newer gcstream's key): incomplete, and the reason
  // names the key rather than only a missing t_end.
  for (const std::string& f : {(d.path / "config.yaml").string(), rd.used_parameters()}) {
    std::ifstream in(f);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto at = text.find("Gravity:\n");
    REQUIRE(at != std::string::npos);
    text.insert(at + 9, "  fmm_future_knob: 1\n");
    std::ofstream(f) << text;
  }
  c = suite::verify_completion(d.path.string());
  CHECK(!c.complete);
  CHECK_THAT(c.reason, Catch::Contains("used_parameters.yaml (") && Catch::Contains("fmm_future_knob") &&
                           Catch::Contains("gives Integration:t_end"));
  std::filesystem::remove(rd.used_parameters());
  std::filesystem::remove(d.path / "config.yaml");
  CHECK_THAT(suite::verify_completion(d.path.string()).reason, Catch::Contains("used_parameters.yaml (missing)"));

  // No snapshot at all.
  const test::TempDir empty("completion-empty");
  CHECK(suite::verify_completion(empty.path.string()).reason == "no snapshot");
}
