#pragma once
// The `gcstream run` command line of one suite run: a fresh start from its config.yaml,
// or a restart from its checkpoint. tools/cli's sbatch script makes the same choice in
// bash (suite/slurm_script.cpp).
#include <string>
#include <vector>

namespace gcstream::suite {

std::vector<std::string> run_arguments(const std::string& exe, const std::string& run_dir, bool restart,
                                       const std::string& device);

// This program's own path (/proc/self/exe), for the children it starts.
std::string self_executable();

}  // namespace gcstream::suite
