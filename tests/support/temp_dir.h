// An empty directory of its own under the system's temporary folder for one test,
// removed with everything in it when the test ends.
#pragma once
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace gcstream::test {

struct TempDir {
  std::filesystem::path path;
  // NAME tells tests apart; the process id, runs of the same test in parallel.
  explicit TempDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() / ("gcstream-" + name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  // Writes `text` to the file `name` in it; returns the file's path.
  std::string write(const std::string& name, const std::string& text) const {
    const auto file = path / name;
    std::ofstream(file) << text;
    return file.string();
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

}  // namespace gcstream::test
