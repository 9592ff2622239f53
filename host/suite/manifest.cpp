#include "suite/manifest.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "io/atomic_file.h"
#include "suite/suite_error.h"

namespace gcstream::suite {

namespace fs = std::filesystem;

nlohmann::json make_manifest(const SuiteSpec& spec, const std::vector<PlannedRun>& runs) {
  nlohmann::json keys = nlohmann::json::array();
  for (const auto& a : spec.grid) keys.push_back(a.name);
  nlohmann::json list = nlohmann::json::array();
  for (const auto& r : runs) {
    nlohmann::json params = nlohmann::json::object();
    for (const auto& [k, v] : r.parameters) params[k] = v;
    nlohmann::json j{{"name", r.name}, {"directory", "runs/" + r.name}, {"seed", r.seed}, {"parameters", params},
                     {"state", "pending"}};
    if (r.has_subhalo)
      j.update({{"model", r.model}, {"r_p", r.r_p}, {"v_t", r.v_t}, {"v_circ", r.v_circ},
                {"L0_over_Lcirc", r.L0_over_Lcirc}});
    list.push_back(j);
  }
  return {{"format", "gcstream suite manifest"}, {"version", 1}, {"suite", spec.name}, {"seed", spec.seed},
          {"source", spec.source}, {"grid_keys", keys}, {"runs", list}, {"slurm_jobs", nlohmann::json::array()}};
}

nlohmann::json read_manifest(const std::string& dir) {
  const std::string path = (fs::path(dir) / "manifest.json").string();
  std::ifstream in(path);
  if (!in) throw SuiteError(dir + ": not a planned suite (no manifest.json; run gcstream suite plan SUITE.yaml --out " + dir + ")");
  try {
    nlohmann::json j = nlohmann::json::parse(in);
    if (!j.contains("runs") || !j["runs"].is_array()) throw SuiteError(path + ": no runs list");
    return j;
  } catch (const nlohmann::json::exception& e) {
    throw SuiteError(path + ": unreadable manifest: " + e.what());
  }
}

void write_manifest(const std::string& dir, const nlohmann::json& manifest) {
  io::write_text_file((fs::path(dir) / "manifest.json").string(), manifest.dump(2) + "\n");
}

std::string run_directory(const std::string& dir, const nlohmann::json& run) {
  return (fs::path(dir) / run.at("directory").get<std::string>()).string();
}

std::vector<nlohmann::json> named_runs(const nlohmann::json& manifest, const std::string& dir,
                                       const std::vector<std::string>& names) {
  std::vector<nlohmann::json> all(manifest["runs"].begin(), manifest["runs"].end());
  if (names.empty()) return all;
  std::map<std::string, nlohmann::json> by_name;
  for (const auto& r : all) by_name[r.at("name").get<std::string>()] = r;
  std::vector<nlohmann::json> picked;
  std::set<std::string> seen;
  for (const auto& name : names) {
    const auto it = by_name.find(name);
    if (it == by_name.end())
      throw SuiteError("--runs: no run " + name + " in suite " + dir + " (gcstream suite status " + dir + " lists its " +
                       std::to_string(all.size()) + " runs)");
    if (!seen.insert(name).second) throw SuiteError("--runs names " + name + " twice");
    picked.push_back(it->second);
  }
  return picked;
}

}  // namespace gcstream::suite
