#pragma once
// Helpers of the suite end-to-end tests: planning the smoke suite into a temporary
// folder, reading the status JSON, comparing final snapshots dataset by dataset.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "e2e/gcstream_process.h"

// gcstream() of gcstream_process.h under a name that the engine's namespace gcstream
// (io/snapshot.h below) does not make ambiguous.
namespace {
Result run_gcstream(const std::string& args, const std::string& env = "") { return gcstream(args, env); }
}  // namespace

#include "io/snapshot.h"

namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("gcstream-suite-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json status_json(const fs::path& dir) {
  const auto r = run_gcstream("suite status " + dir.string() + " --json -");
  REQUIRE(r.status == 0);
  return nlohmann::json::parse(r.out);
}

std::map<std::string, nlohmann::json> by_name(const nlohmann::json& records) {
  std::map<std::string, nlohmann::json> m;
  for (const auto& r : records) m[r.at("name").get<std::string>()] = r;
  return m;
}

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

}  // namespace
