#include "run/output_dir.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace gcstream::run {
namespace fs = std::filesystem;

void prepare_output_directory(const std::string& dir, bool overwrite) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw std::runtime_error("output path '" + dir + "' exists and is not a directory");
    if (!fs::is_empty(dir, ec) && !overwrite)
      throw std::runtime_error("output directory '" + dir +
                               "' already holds a run; choose another (--out), continue it (--restart " + dir +
                               ") or set -P Output:overwrite=true");
  }
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create output directory '" + dir + "': " + ec.message());
}

void write_text_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp);
    out << text;
    out.close();
    if (!out) throw std::runtime_error("cannot write " + path);
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot write " + path + ": " + ec.message());
}

}  // namespace gcstream::run
