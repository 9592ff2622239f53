#pragma once
// The analysis behind `gcstream analyze` and `gcstream plot`: one snapshot or every
// snapshot of a run directory through analysis::analyze_snapshot, the human table,
// the JSON document and, for the figures, a per-particle export of the last snapshot.
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "io/snapshot.h"

namespace gcstream::cli {

struct AnalyzeOptions {
  std::string input;  // SNAPSHOT or RUN_DIR
  std::string species = "stars";
  std::vector<double> segment_deg{5.0};
  std::vector<double> segment_kpc;  // non-empty: lengths along the stream instead of degrees
  std::size_t stars_per_segment = 0;
  double clip_sigma = 0;            // 0: the paper's plain dispersion; > 0: the clipped estimator
  double wrap_window_sigma = 10;    // other-wrap cut in depth sigmas (analysis/wraps.h); 0: none
  std::size_t min_stars_per_segment = 20;
  std::size_t min_stream_stars = 100;
  int track_degree = 3;
  double mask_radius_kpc = 0.2;
  std::string observer = "schoenrich2010";
  double from_gyr = 0;       // time series: fit snapshots from this time on
  std::string linalg = "cpu";  // cpu | clblast
  std::string device;          // OpenCL device for clblast
  io::SnapshotUnits units = io::SnapshotUnits::from_file;  // --units: of a file without unit attributes
};

// Registers the options above (not `input`) on a subcommand.
void add_analyze_options(CLI::App* sub, AnalyzeOptions& o);

struct AnalyzeOutput {
  nlohmann::json report;  // {"input", "observer", "options", "snapshots": [...], "time_series": [...] (run dir)}
  nlohmann::json points;  // the last snapshot's stream coordinates, for plot_stream.py
  bool is_run_dir = false;
};

// Prints the table to `table` as it goes. Throws one-line errors for bad input.
AnalyzeOutput run_analysis(const AnalyzeOptions& o, std::FILE* table);

}  // namespace gcstream::cli
