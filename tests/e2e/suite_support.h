#pragma once
// Helpers of the suite end-to-end tests: temporary folders, files, the status JSON.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <cstdlib>
#include <map>

#include "e2e/gcstream_process.h"

// gcstream() of gcstream_process.h under a name that the engine's namespace gcstream
// (engine headers included after this one) does not make ambiguous.
namespace {
Result run_gcstream(const std::string& args, const std::string& env = "") { return gcstream(args, env); }
}  // namespace


namespace {

namespace fs = std::filesystem;

const std::string kSource = GCSTREAM_SOURCE_DIR;

inline fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("gcstream-suite-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline nlohmann::json status_json(const fs::path& dir) {
  const auto r = run_gcstream("suite status " + dir.string() + " --json -");
  REQUIRE(r.status == 0);
  return nlohmann::json::parse(r.out);
}

inline std::map<std::string, nlohmann::json> by_name(const nlohmann::json& records) {
  std::map<std::string, nlohmann::json> m;
  for (const auto& r : records) m[r.at("name").get<std::string>()] = r;
  return m;
}

// Starts the test cluster; stops it (only its own processes) when it goes out of scope,
// or, through the script's watcher, when this process dies.
struct TestCluster {
  fs::path dir;
  explicit TestCluster(fs::path d) : dir(std::move(d)) {
    // With this process's id: the cluster is stopped also when a signal ends the test.
    const std::string cmd =
        kSource + "/tools/slurm-test-cluster start " + dir.string() + " " + std::to_string(::getpid()) + " > /dev/null";
    // tools/setup installs slurm-wlm and munge: a missing Slurm is a failure, not a skip.
    REQUIRE(std::system(cmd.c_str()) == 0);
    ::setenv("SLURM_CONF", (dir / "etc" / "slurm.conf").c_str(), 1);
  }
  ~TestCluster() {
    const std::string cmd = kSource + "/tools/slurm-test-cluster stop " + dir.string();
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "could not stop the test cluster in %s\n", dir.c_str());
    ::unsetenv("SLURM_CONF");
  }
};

// A suite of short runs (SCo, the smoke suite's set-up to 1.5 Gyr: a few seconds each),
// one per launch speed in `v_t_list` (YAML, e.g. "[-11.7, 11.7]").
inline std::string short_runs_suite(const std::string& name, const std::string& v_t_list) {
  return "Suite:\n  name: " + name + "\n  seed: 7\n" + R"(Base:
  HostGalaxy: {model: DB98}
  Subhalo: {model: SCo, particle_mass: 1e6, softening: 0.05}
  Cluster: {W0: 2.5, tidal_radius: 0.2, mass: 5e4, particle_mass: 25, softening: 0.002, r_p: 0.5}
  Orbit: {radius: 60, eccentricity: 0.5}
  Integration: {t_end: 1.5, dt_max: 1, fixed_step: true}
  Gravity: {solver: direct}
  Output: {snapshot_interval: 0.5, diagnostics_interval: 10}
Grid:
)" + "  Cluster:v_t: " + v_t_list + "\n";
}

}  // namespace
