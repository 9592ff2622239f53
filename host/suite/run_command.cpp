#include "suite/run_command.h"

#include <filesystem>

namespace gcstream::suite {

std::vector<std::string> run_arguments(const std::string& exe, const std::string& run_dir, bool restart,
                                       const std::string& device) {
  // The planned directory holds config.yaml, so a fresh start writes over it.
  std::vector<std::string> a = restart ? std::vector<std::string>{exe, "run", "--restart", run_dir}
                                       : std::vector<std::string>{exe, "run", run_dir + "/config.yaml", "--out", run_dir,
                                                                  "-P", "Output:overwrite=true"};
  a.push_back("--no-plot");
  if (!device.empty()) a.insert(a.end(), {"--device", device});
  return a;
}

std::string self_executable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? "gcstream" : p.string();
}

}  // namespace gcstream::suite
