#pragma once
// `gcstream analyze`'s options and table. The numbers, the JSON report and the export
// are analysis/analyze_report.h's; the CLI registers the options and prints the table
// (also for `gcstream plot`, `gcstream run` and `suite collect`).
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "analysis/analyze_report.h"
#include "io/snapshot.h"

namespace gcstream::cli {

using AnalyzeOptions = analysis::AnalyzeOptions;
using AnalyzeOutput = analysis::AnalyzeOutput;

// Registers the options of AnalyzeOptions (not `input`) on a subcommand.
void add_analyze_options(CLI::App* sub, AnalyzeOptions& o);

// analysis::analyze_report, printing the table to `table` as it goes. Throws one-line
// errors for bad input.
AnalyzeOutput run_analysis(const AnalyzeOptions& o, std::FILE* table);

}  // namespace gcstream::cli
