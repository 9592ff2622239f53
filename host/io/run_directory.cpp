#include "io/run_directory.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "io/atomic_file.h"
#include "io/directory_lock.h"

namespace gcstream::io {
namespace fs = std::filesystem;

std::string RunDirectory::file(const char* name) const { return (fs::path(path_) / name).string(); }

std::string RunDirectory::snapshot(std::size_t k) const {
  char buf[32];
  std::snprintf(buf, sizeof buf, "snapshot_%03zu.hdf5", k);
  return file(buf);
}
std::string RunDirectory::diagnostics() const { return file("diagnostics.csv"); }
std::string RunDirectory::checkpoint() const { return file("checkpoint.h5"); }
std::string RunDirectory::previous_checkpoint() const { return file("checkpoint.prev.h5"); }
std::string RunDirectory::used_parameters() const { return file("used_parameters.yaml"); }
std::string RunDirectory::status() const { return file("status.json"); }
std::string RunDirectory::stop_file() const { return file("stop"); }
std::string RunDirectory::figures() const { return file("figures"); }

bool RunDirectory::exists() const {
  std::error_code ec;
  return fs::is_directory(path_, ec);
}

bool RunDirectory::has_checkpoint() const {
  std::error_code ec;
  return fs::exists(checkpoint(), ec) || fs::exists(previous_checkpoint(), ec);
}

std::vector<std::string> RunDirectory::snapshots() const {
  std::error_code ec;
  if (!exists()) throw std::runtime_error(path_ + ": not a run directory");
  std::vector<std::pair<unsigned long long, std::string>> numbered;
  for (const auto& e : fs::directory_iterator(path_, ec)) {
    const std::string name = e.path().filename().string();
    const auto n = snapshot_number(name);
    if (n) numbered.push_back({*n, e.path().string()});
  }
  if (numbered.empty()) throw std::runtime_error(path_ + ": no snapshot_NNN.hdf5 files in the run directory");
  // By number: the padding is 3 digits, so snapshot_1000 sorts before snapshot_999 as text.
  std::sort(numbered.begin(), numbered.end());
  std::vector<std::string> files;
  for (auto& [n, f] : numbered) files.push_back(std::move(f));
  return files;
}

std::optional<unsigned long long> snapshot_number(const std::string& name) {
  static const std::string prefix = "snapshot_", suffix = ".hdf5";
  if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return std::nullopt;
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.size() > 18 || digits.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  return std::stoull(digits);
}

bool RunDirectory::holds_run_files() const {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(path_, ec))
    if (!is_lock_file(e.path().filename().string())) return true;
  return false;
}

void RunDirectory::prepare_new(bool overwrite) const {
  std::error_code ec;
  if (fs::exists(path_, ec)) {
    if (!fs::is_directory(path_, ec))
      throw std::runtime_error("output path '" + path_ + "' exists and is not a directory");
    if (holds_run_files() && !overwrite)
      throw std::runtime_error("output directory '" + path_ +
                               "' already holds a run; choose another (--out), continue it (--restart " + path_ +
                               ") or set -P Output:overwrite=true");
  }
  fs::create_directories(path_, ec);
  if (ec) throw std::runtime_error("cannot create output directory '" + path_ + "': " + ec.message());
}

void RunDirectory::write_text(const std::string& file, const std::string& text) const { write_text_file(file, text); }

bool RunDirectory::take_stop_request() const {
  struct stat st {};
  const std::string stop = stop_file();
  if (::stat(stop.c_str(), &st) != 0) return false;
  std::remove(stop.c_str());
  return true;
}

}  // namespace gcstream::io
