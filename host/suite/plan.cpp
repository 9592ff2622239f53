#include "suite/plan.h"

#include <chrono>
#include <ctime>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "io/atomic_file.h"
#include "suite/grid.h"
#include "suite/manifest.h"
#include "suite/suite_error.h"

namespace gcstream::suite {
namespace {

namespace fs = std::filesystem;

std::string utc_stamp() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%SZ", std::gmtime(&t));
  return buf;
}

// The run names of an existing plan whose config.yaml equals the new one.
std::set<std::string> unchanged_runs(const std::string& dir, const std::vector<PlannedRun>& runs) {
  std::set<std::string> same;
  for (const auto& r : runs) {
    const fs::path cfg = fs::path(dir) / "runs" / r.name / "config.yaml";
    if (!fs::exists(cfg)) continue;
    try {
      if (config::RunConfig::load(cfg.string()) == r.config) same.insert(r.name);
    } catch (const std::exception&) {
      // an edited, invalid config differs from the plan
    }
  }
  return same;
}

// Outputs beyond the planned config.yaml (a run was started there).
bool has_outputs(const fs::path& run_dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(run_dir, ec))
    if (e.path().filename() != "config.yaml") return true;
  return false;
}

// The base config's values, less those its Subhalo preset filled in: a grid over
// Subhalo:model must re-resolve them for each model.
std::string base_without_presets(const config::RunConfig& base) {
  std::istringstream in(base.to_yaml(false));
  std::string out, section;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != ' ' && line.back() == ':') section = line.substr(0, line.size() - 1);
    const auto colon = line.find(':');
    if (line.rfind("  ", 0) == 0 && colon != std::string::npos) {
      const std::string key = line.substr(2, colon - 2);
      if (config::find_parameter(section, key) && base.origin(section, key) == config::Origin::Preset) continue;
    }
    out += line + "\n";
  }
  return out;
}

}  // namespace

PlanResult plan_suite(const std::string& suite_file, const std::string& dir, bool overwrite) {
  const SuiteSpec spec = load_suite(suite_file);
  const std::vector<PlannedRun> runs = expand_grid(spec);  // validates every run first
  const std::string resolved = resolved_suite_yaml(spec, base_without_presets(base_config(spec)));
  PlanResult result;
  result.runs = runs.size();

  std::error_code ec;
  nlohmann::json old_jobs = nlohmann::json::array();
  std::vector<std::string> old_names;
  if (fs::exists(dir, ec) && !fs::is_empty(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw SuiteError(dir + " exists and is not a directory");
    if (!fs::exists(fs::path(dir) / "manifest.json"))
      throw SuiteError(dir + " exists and is not a planned suite (no manifest.json); choose another --out");
    const auto old = read_manifest(dir);
    for (const auto& r : old["runs"]) old_names.push_back(r.at("name").get<std::string>());
    if (old.contains("slurm_jobs")) old_jobs = old["slurm_jobs"];
    const auto same = unchanged_runs(dir, runs);
    std::set<std::string> new_names;
    for (const auto& r : runs) new_names.insert(r.name);
    const bool identical = same.size() == runs.size() && std::set<std::string>(old_names.begin(), old_names.end()) == new_names;
    if (identical) {
      result.unchanged = true;
      return result;
    }
    if (!overwrite) {
      std::string first;
      for (const auto& r : runs)
        if (!same.count(r.name)) { first = r.name; break; }
      for (const auto& n : old_names)
        if (first.empty() && !new_names.count(n)) first = n;
      throw SuiteError(dir + " was planned from a different suite (" + std::to_string(runs.size() - same.size()) +
                       " of " + std::to_string(runs.size()) + " runs differ, e.g. " + first +
                       "); nothing changed: choose another --out or pass --overwrite");
    }
    // Overwrite: move aside every run directory that has outputs and a changed (or no)
    // plan. A run dropped from the plan before it ran holds only the config.yaml the
    // plan wrote: it goes, so that runs/ lists the suite's runs alone.
    const std::string stamp = utc_stamp();
    for (const auto& n : old_names) {
      const fs::path rd = fs::path(dir) / "runs" / n;
      if (same.count(n) || !fs::exists(rd)) continue;
      if (!has_outputs(rd)) {
        if (!new_names.count(n)) {
          fs::remove(rd / "config.yaml", ec);
          fs::remove(rd, ec);  // only if nothing else is there
        }
        continue;
      }
      const fs::path to = fs::path(dir) / "replaced" / (n + "-" + stamp);
      fs::create_directories(to.parent_path());
      fs::rename(rd, to, ec);
      if (ec) throw SuiteError("cannot move " + rd.string() + " aside to " + to.string() + ": " + ec.message());
      ++result.replaced;
    }
  }

  fs::create_directories(fs::path(dir) / "runs", ec);
  if (ec) throw SuiteError("cannot create " + dir + "/runs: " + ec.message());
  for (const auto& r : runs) {
    const fs::path rd = fs::path(dir) / "runs" / r.name;
    fs::create_directories(rd, ec);
    if (ec) throw SuiteError("cannot create " + rd.string() + ": " + ec.message());
    io::write_text_file((rd / "config.yaml").string(), r.config.to_yaml(true));
  }
  io::write_text_file((fs::path(dir) / "suite.yaml").string(), resolved);
  auto manifest = make_manifest(spec, runs);
  manifest["slurm_jobs"] = old_jobs;
  write_manifest(dir, manifest);
  return result;
}

}  // namespace gcstream::suite
