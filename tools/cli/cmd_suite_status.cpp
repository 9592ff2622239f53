// gcstream suite status DIR: one line per run from the manifest, the run directories
// and, for recorded Slurm jobs, the scheduler (scontrol; suite/scheduler_state.h, the
// judgement suite run and submit share); counts and the device time still to spend,
// estimated from the finished runs.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "cli/json_output.h"
#include "cli/suite_commands.h"
#include "suite/manifest.h"
#include "suite/run_state.h"
#include "suite/scheduler_state.h"

namespace gcstream::cli {
namespace {

using nlohmann::json;

// A grid value as JSON: a number where it reads as one.
json grid_value(const std::string& text) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (!text.empty() && *end == '\0' && std::isfinite(x)) return x;
  return text;
}

json num_or_null(double x) { return x >= 0 ? json(x) : json(nullptr); }

}  // namespace

int run_suite_status(const SuiteStatusOptions& o) {
  const auto manifest = suite::read_manifest(o.dir);
  const auto view = suite::read_scheduler(o.dir, manifest);
  std::FILE* out = table_stream(o.json);
  json records = json::array();
  std::map<std::string, int> counts;
  double done_wall = 0;
  int done_with_wall = 0;
  std::fprintf(out, "%-24s %-11s %6s %-6s %7s %12s %10s %9s  %s\n", "run", "state", "model", "r_p", "v_t", "L0/Lcirc",
               "t [Gyr]", "wall [s]", "detail");
  for (const auto& r : manifest["runs"]) {
    const std::string name = r.at("name");
    std::string detail;
    const auto s = suite::judged_run_state(suite::run_directory(o.dir, r), name, view, &detail);
    if (s.state == "failed") detail = s.error + (detail.empty() ? "" : " [" + detail + "]");
    if (s.state == "stale") detail = s.reason + "; gcstream suite reset " + o.dir + " " + name + (detail.empty() ? "" : " [" + detail + "]");
    if (s.state == "interrupted" && !s.reason.empty()) detail = "stopped (" + s.reason + ")" + (detail.empty() ? "" : "; " + detail);
    ++counts[s.state];
    if (s.state == "done" && s.wall_s > 0) done_wall += s.wall_s, ++done_with_wall;
    char t[32] = "-", w[32] = "-";
    if (s.t_gyr >= 0) std::snprintf(t, sizeof t, "%.4f", s.t_gyr);
    if (s.wall_s >= 0) std::snprintf(w, sizeof w, "%.1f", s.wall_s);
    char rp[16] = "-", vt[16] = "-", ratio[16] = "-";
    if (r.contains("model")) {
      std::snprintf(rp, sizeof rp, "%.2f", r["r_p"].get<double>());
      std::snprintf(vt, sizeof vt, "%+.1f", r["v_t"].get<double>());
      std::snprintf(ratio, sizeof ratio, "%+.3f", r["L0_over_Lcirc"].get<double>());
    }
    std::fprintf(out, "%-24s %-11s %6s %-6s %7s %12s %10s %9s  %s\n", name.c_str(), s.state.c_str(),
                 r.contains("model") ? r["model"].get<std::string>().c_str() : "-", rp, vt, ratio, t, w, detail.c_str());
    json rec{{"name", name}, {"state", s.state}, {"t_gyr", num_or_null(s.t_gyr)}, {"t_end_gyr", num_or_null(s.t_end_gyr)},
             {"wall_s", num_or_null(s.wall_s)}, {"restartable", s.restartable}, {"attempts", s.attempts},
             {"directory", r.at("directory")}, {"seed", r.at("seed")}};
    if (!s.error.empty()) rec["error"] = s.error;
    if (!s.reason.empty()) rec["reason"] = s.reason;
    if (!detail.empty()) rec["detail"] = detail;
    for (const char* k : {"model", "r_p", "v_t", "L0_over_Lcirc"})
      if (r.contains(k)) rec[k] = r[k];
    for (const auto& [k, v] : r["parameters"].items()) rec[k] = grid_value(v.get<std::string>());
    records.push_back(rec);
  }
  const int total = static_cast<int>(manifest["runs"].size()), done = counts["done"];
  std::fprintf(out, "%d runs: %d done, %d running, %d pending, %d interrupted, %d failed", total, done, counts["running"],
               counts["pending"], counts["interrupted"], counts["failed"]);
  if (counts["stale"] > 0) std::fprintf(out, ", %d stale", counts["stale"]);
  if (done_with_wall > 0 && total > done) {
    const double mean = done_wall / done_with_wall;
    std::fprintf(out, "; about %.2f device-hours left (%d runs x %.0f s, the mean of the finished runs; one device each)",
                 (total - done) * mean / 3600, total - done, mean);
  }
  std::fprintf(out, "\n");
  write_json(o.json, records);
  return 0;
}

}  // namespace gcstream::cli
