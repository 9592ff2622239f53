#pragma once
// The parts of `gcstream suite` that have more than a few lines: status, collect and
// compare.
#include <string>
#include <vector>

namespace gcstream::cli {

struct SuiteStatusOptions {
  std::string dir, json;
};
int run_suite_status(const SuiteStatusOptions& o);

struct SuiteCollectOptions {
  std::string dir, json;
  std::vector<double> segment_deg{5.0};
};
int run_suite_collect(const SuiteCollectOptions& o);

struct SuiteCompareOptions {
  std::string dir, reference, reference_suite, scatter, json;  // reference_suite "": dir
};
int run_suite_compare(const SuiteCompareOptions& o);

}  // namespace gcstream::cli
