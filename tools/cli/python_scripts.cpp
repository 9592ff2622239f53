#include "cli/python_scripts.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace gcstream::cli {

namespace fs = std::filesystem;

std::string scripts_dir(const std::string& given) {
  if (!given.empty()) return given;
  if (const char* env = std::getenv("GCSTREAM_SCRIPTS")) return env;
  const fs::path here = fs::path(GCSTREAM_SOURCE_DIR) / "tools";
  if (fs::exists(here / "plot_stream.py")) return here.string();
  throw std::runtime_error("cannot find the plot_*.py scripts; pass --scripts DIR or set GCSTREAM_SCRIPTS");
}

std::string source_data_file(const std::string& relative) { return (fs::path(GCSTREAM_SOURCE_DIR) / relative).string(); }

std::string python_interpreter(const std::string& given) {
  if (!given.empty()) return given;
  return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace gcstream::cli
