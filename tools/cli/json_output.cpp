#include "cli/json_output.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <unistd.h>

namespace gcstream::cli {

void write_json(const std::string& path, const nlohmann::json& doc) {
  if (path.empty()) return;
  const std::string text = doc.dump(2) + "\n";
  if (path == "-") {
    std::cout << text << std::flush;
    return;
  }
  namespace fs = std::filesystem;
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error("cannot write JSON output '" + path + "': cannot create " + tmp);
    out << text;
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error("cannot write JSON output '" + path + "' (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write JSON output '" + path + "': " + ec.message());
  }
}

std::FILE* table_stream(const std::string& json_path) { return json_path == "-" ? stderr : stdout; }

}  // namespace gcstream::cli
