#pragma once
// Running an external program (sbatch, squeue, scontrol) and capturing its output.
#include <string>
#include <vector>

namespace gcstream::suite {

struct ProcessResult {
  int status = -1;  // exit status; 127: not found
  std::string out, err;
};

// Runs argv[0] found on PATH; never throws for a failing program.
ProcessResult run_process(const std::vector<std::string>& argv);

// Whether a program is on PATH.
bool on_path(const std::string& program);

}  // namespace gcstream::suite
