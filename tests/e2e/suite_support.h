#pragma once
// Helpers of the suite end-to-end tests: temporary folders, files, the status JSON.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "e2e/gcstream_process.h"

// gcstream() of gcstream_process.h under a name that the engine's namespace gcstream
// (engine headers included after this one) does not make ambiguous.
namespace {
Result run_gcstream(const std::string& args, const std::string& env = "") { return gcstream(args, env); }
}  // namespace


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

}  // namespace
