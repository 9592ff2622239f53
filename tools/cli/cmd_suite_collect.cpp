// gcstream suite collect DIR: the suite's results table (results/suite_results.h:
// every finished run's final snapshot through the code of `gcstream analyze`, cached,
// into DIR/results.csv, results.json and seed_scatter.json), printed as it is made: a
// line per run, the mean and scatter between the seeds of each grid point, a summary.
#include <cmath>
#include <cstdio>

#include "cli/json_output.h"
#include "cli/suite_commands.h"
#include "analysis/report_json.h"
#include "analysis/suite_results.h"

namespace gcstream::cli {
namespace {

using nlohmann::json;
using analysis::CollectedRun;

void print_run(const CollectedRun& r, std::FILE* out) {
  const json& rec = r.record;
  const std::string name = rec["name"];
  switch (r.outcome) {
    case CollectedRun::Outcome::unfinished:
      std::fprintf(out, "%-24s %s\n", name.c_str(), rec["reason"].get<std::string>().c_str());
      return;
    case CollectedRun::Outcome::incomplete:
      std::fprintf(out, "%-24s incomplete: %s\n", name.c_str(), r.note.c_str());
      return;
    case CollectedRun::Outcome::measured:
      break;
  }
  if (!r.note.empty()) std::fprintf(out, "%s: no history columns (%s)\n", name.c_str(), r.note.c_str());
  const json& st = rec["statistics"][0];
  if (rec["status"] == "ok")
    std::fprintf(out, "%-24s f_GC %.3f  n_stream %5d  w %.1f +- %.1f pc  sigma_Lz %.2f +- %.2f  sigma_vlos %.3f +- %.3f\n",
                 name.c_str(), rec["f_gc"].get<double>(), rec["n_stream"].get<int>(), analysis::number_or_nan(st, "w_pc"),
                 analysis::number_or_nan(st, "w_pc_err"), analysis::number_or_nan(st, "sigma_lz"),
                 analysis::number_or_nan(st, "sigma_lz_err"), analysis::number_or_nan(st, "sigma_vlos"),
                 analysis::number_or_nan(st, "sigma_vlos_err"));
  else
    std::fprintf(out, "%-24s no stream: %s\n", name.c_str(), rec.value("reason", "").c_str());
}

// Per grid point with several finished seeds: mean and scatter of each column.
void print_seed_scatter(const analysis::SeedScatter& seeds, std::FILE* out) {
  for (const auto& p : seeds.points) {
    std::fprintf(out, "between seeds, %s:\n", p["point"] == "" ? "every run (one grid point)" : p["point"].get<std::string>().c_str());
    for (const auto& c : seeds.columns) {
      if (!p["statistics"].contains(c)) continue;
      const json& st = p["statistics"][c];
      std::fprintf(out, "  %-24s %zu runs  mean %.4g +- %.3g  scatter %.3g\n", c.c_str(), st["n"].get<std::size_t>(),
                   st["mean"].get<double>(), st["mean_err"].get<double>(), st["scatter"].get<double>());
    }
  }
}

}  // namespace

int run_suite_collect(const SuiteCollectOptions& o) {
  std::FILE* out = table_stream(o.json);
  analysis::Collection c = analysis::collect_runs(o.dir, o.segment_deg, [out](const CollectedRun& r) { print_run(r, out); });
  analysis::write_results_table(c);
  print_seed_scatter(c.seeds, out);
  analysis::write_seed_scatter(c);
  std::fprintf(out, "collected %zu finished runs of %zu (%zu with a stream; %zu analyzed, %zu from the cache) into %s/results.csv and results.json\n",
               c.results.size() - c.unfinished.size(), c.results.size(), c.streams, c.analyzed, c.cached, o.dir.c_str());
  if (!c.unfinished.empty()) {
    std::fprintf(out, "not collected (%zu, listed with their reason):", c.unfinished.size());
    for (const auto& n : c.unfinished) std::fprintf(out, " %s", n.c_str());
    std::fprintf(out, "\n");
  }
  write_json(o.json, c.results);
  return 0;
}

}  // namespace gcstream::cli
