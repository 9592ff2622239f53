#pragma once
// The figures of a run directory (what `gcstream plot` draws and `gcstream run` ends
// with): the analysis of every snapshot as JSON, then the tools/plot_*.py scripts on it
// and on diagnostics.csv, each writing one PNG.
#include <cstdio>
#include <string>
#include <vector>

#include "cli/analyze_report.h"

namespace gcstream::cli {

struct FigureRequest {
  AnalyzeOptions analysis;  // analysis.input: the run directory
  std::string out;          // default RUN_DIR/figures
  std::string python;       // default /usr/bin/python3 (Debian's, which has matplotlib and h5py)
  std::string scripts;      // default: the tools/ folder of this source tree, or $GCSTREAM_SCRIPTS
};

struct Figures {
  std::string folder;
  std::vector<std::string> pngs;     // written
  std::vector<std::string> failed;   // scripts that failed (their message went to stderr)
};

// Runs the analysis (its table to `table`) and the scripts. Throws a one-line error when
// the input is not a run directory or the scripts cannot be found.
Figures write_figures(const FigureRequest& request, std::FILE* table);

}  // namespace gcstream::cli
