#pragma once
#include "cli/analyze_report.h"
#include "cli/bench_common.h"

namespace gcstream::cli {

// gcstream bench analyze SNAPSHOT: seconds for `gcstream analyze SNAPSHOT` (read, remnant
// search and unbinding, frame, track, statistics), with the same analysis options.
struct BenchAnalyzeOptions {
  BenchCommon common{"", "", 3, 0};
  AnalyzeOptions analysis;
};

int run_bench_analyze(const BenchAnalyzeOptions& o);

}  // namespace gcstream::cli
