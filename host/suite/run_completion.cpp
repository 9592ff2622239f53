#include "suite/run_completion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "config/run_config.h"
#include "io/run_directory.h"
#include "io/snapshot.h"
#include "units.h"

namespace gcstream::suite {
namespace {

namespace fs = std::filesystem;

struct EndTime {
  double t_end_gyr = -1, dt_max_gyr = 0;
  std::string problem;  // why t_end is missing: "missing", or the file's read error
};

// Integration:t_end and dt_max of a config file; t_end < 0 when it is missing or unreadable.
EndTime end_time(const std::string& path) {
  EndTime e;
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    e.problem = "missing";
    return e;
  }
  try {
    const auto cfg = config::RunConfig::load(path);
    e.t_end_gyr = cfg.real("Integration", "t_end");
    e.dt_max_gyr = cfg.real("Integration", "dt_max") / 1000.0;
  } catch (const std::exception& x) {
    // A run written by a newer gcstream holds keys this one does not know: say so.
    e.t_end_gyr = -1;
    e.problem = x.what();
  }
  return e;
}

}  // namespace

RunCompletion verify_completion(const std::string& run_dir) {
  RunCompletion c;
  const io::RunDirectory rd(run_dir);
  try {
    c.last_snapshot = rd.snapshots().back();
  } catch (const std::exception&) {
    c.reason = "no snapshot";
    return c;
  }
  const EndTime used = end_time(rd.used_parameters());
  const EndTime planned = end_time((fs::path(run_dir) / "config.yaml").string());
  if (used.t_end_gyr < 0 && planned.t_end_gyr < 0) {
    c.reason = "neither used_parameters.yaml (" + used.problem + ") nor config.yaml (" + planned.problem +
               ") gives Integration:t_end";
    return c;
  }
  c.t_end_gyr = std::max(used.t_end_gyr, planned.t_end_gyr);
  try {
    c.t_snapshot_gyr = io::read_snapshot(c.last_snapshot).time * units::time_unit_gyr;
  } catch (const std::exception& e) {
    c.reason = std::string("its last snapshot does not read: ") + e.what();
    return c;
  }
  // The end falls on a whole step of dt_max: within half a step of t_end.
  const double tolerance = 0.5 * std::max({used.dt_max_gyr, planned.dt_max_gyr, 1e-6});
  c.complete = std::fabs(c.t_snapshot_gyr - c.t_end_gyr) <= tolerance;
  if (!c.complete) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "its last snapshot (%s) is at t = %.4g Gyr, not at t_end = %.4g Gyr",
                  fs::path(c.last_snapshot).filename().c_str(), c.t_snapshot_gyr, c.t_end_gyr);
    c.reason = buf;
  }
  return c;
}

}  // namespace gcstream::suite
