#pragma once
// `gcstream suite plan`: DIR/suite.yaml (the resolved suite), DIR/runs/NAME/config.yaml
// for every run and DIR/manifest.json. Every run is validated before anything is
// written; an existing DIR is refused unless it holds the identical plan (a no-op) or
// overwrite is set (then run directories whose config changed are moved to
// DIR/replaced/, never deleted).
#include <cstdio>
#include <string>

namespace gcstream::suite {

struct PlanResult {
  std::size_t runs = 0;
  bool unchanged = false;    // DIR already held this plan
  std::size_t replaced = 0;  // run directories moved aside by overwrite
};

PlanResult plan_suite(const std::string& suite_file, const std::string& dir, bool overwrite);

}  // namespace gcstream::suite
