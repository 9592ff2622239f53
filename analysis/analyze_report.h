#pragma once
// The numbers of `gcstream analyze` (and of `gcstream plot`, `suite collect`, the Python
// package): one snapshot or every snapshot of a run directory through analyze_snapshot
// into the JSON report that `gcstream analyze --json` writes, and for the figures a
// per-particle export of the last snapshot. Printing is the caller's: it is handed each
// snapshot's analysis as it is made (the CLI's table, cli/analyze_report.h).
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/stream_analysis.h"
#include "io/snapshot.h"

namespace gcstream::analysis {

// The options of `gcstream analyze` (its flags, cli/analyze_report.cpp, say what each is).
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
  io::SnapshotUnits units = io::SnapshotUnits::from_file;  // of a file without unit attributes
};

struct AnalyzeOutput {
  nlohmann::json report;  // {"input", "observer", "options", "snapshots": [...], "time_series": [...] (run dir)}
  nlohmann::json points;  // the last snapshot's stream coordinates, for plot_stream.py
  bool is_run_dir = false;
};

// Called with each snapshot's file (or label) and analysis as soon as it is measured.
using SnapshotObserver = std::function<void(const std::string& file, const StreamAnalysis& a)>;

// o.input, a snapshot or a run directory (every snapshot, and their time series). Throws
// one-line errors for bad input, naming the file.
AnalyzeOutput analyze_report(const AnalyzeOptions& o, const SnapshotObserver& each = {});

// A snapshot already in memory (particles from another code), named `label` in the
// report ("file"); o.input and o.units are not used. The same report as for a file
// holding that snapshot.
AnalyzeOutput analyze_report(const io::Snapshot& snapshot, const std::string& label, const AnalyzeOptions& o,
                             const SnapshotObserver& each = {});

}  // namespace gcstream::analysis
