// gcstream suite compare DIR --reference RUN [--reference-suite DIR2] [--scatter SEEDS]:
// a convergence table. Every finished run of a collected suite against the reference
// run (same initial conditions, the tightest setting; in DIR or in DIR2), each
// difference read against the scatter between seeds that another collected suite
// measured (analysis/run_comparison.h).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "analysis/population_table.h"
#include "analysis/run_comparison.h"
#include "cli/json_output.h"
#include "cli/suite_commands.h"

namespace gcstream::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The scatter of each statistic from seed_scatter.json (a suite directory or the
// file), which must hold one grid point: the seeds of one model.
std::map<std::string, double> read_seed_scatter(const std::string& where, std::string* runs) {
  const std::string path = fs::is_directory(where) ? (fs::path(where) / "seed_scatter.json").string() : where;
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("--scatter: cannot open " + path + " (gcstream suite collect writes it for a suite of seeds)");
  json points;
  try {
    points = json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error("--scatter: " + path + " is not JSON: " + e.what());
  }
  if (!points.is_array() || points.size() != 1 || !points[0].contains("statistics"))
    throw std::runtime_error("--scatter: " + path + " holds " +
                             (points.is_array() ? std::to_string(points.size()) : std::string("no")) +
                             " grid points; it must be the seeds of one grid point");
  std::map<std::string, double> scatter;
  for (const auto& [name, st] : points[0]["statistics"].items()) {
    if (st.contains("scatter") && st["scatter"].is_number()) scatter[name] = st["scatter"].get<double>();
    if (runs->empty() && st.contains("runs")) *runs = std::to_string(st["runs"].size()) + " runs";
  }
  return scatter;
}

analysis::CsvTable collected_table(const std::string& dir) {
  const std::string csv = (fs::path(dir) / "results.csv").string();
  if (!fs::exists(csv)) throw std::runtime_error(dir + " has no results.csv: run gcstream suite collect " + dir + " first");
  return analysis::read_csv(csv);
}

}  // namespace

int run_suite_compare(const SuiteCompareOptions& o) {
  const analysis::CsvTable t = collected_table(o.dir);
  const bool apart =
      !o.reference_suite.empty() && fs::weakly_canonical(o.reference_suite) != fs::weakly_canonical(o.dir);
  const analysis::CsvTable reference_table = apart ? collected_table(o.reference_suite) : analysis::CsvTable{};
  std::string scatter_runs;
  const auto scatter = o.scatter.empty() ? std::map<std::string, double>{} : read_seed_scatter(o.scatter, &scatter_runs);
  const auto runs = apart ? analysis::compare_with_reference(t, reference_table, o.reference, scatter)
                          : analysis::compare_with_reference(t, o.reference, scatter);
  const std::string reference = apart ? o.reference_suite + "/" + o.reference : o.reference;
  std::FILE* out = table_stream(o.json);

  std::fprintf(out, "suite %s: each run against %s", o.dir.c_str(), reference.c_str());
  if (!o.scatter.empty()) std::fprintf(out, "; differences in units of the seed scatter of %s (%s)", o.scatter.c_str(), scatter_runs.c_str());
  std::fprintf(out, "\n%-26s %12s", "quantity", o.reference.c_str());
  for (const auto& r : runs) std::fprintf(out, " %24s", r.run.c_str());
  if (!o.scatter.empty()) std::fprintf(out, " %12s", "seed scatter");
  std::fprintf(out, "\n");
  for (const auto& column : analysis::compared_columns(t)) {
    // The reference value and the scatter from whichever run has this quantity.
    double ref = NAN, sd = NAN;
    for (const auto& r : runs)
      for (const auto& q : r.quantities)
        if (q.quantity == column) ref = q.reference, sd = q.seed_scatter;
    if (!std::isfinite(ref)) continue;
    std::fprintf(out, "%-26s %12.4g", column.c_str(), ref);
    for (const auto& r : runs) {
      char cell[40] = "-";
      for (const auto& q : r.quantities)
        if (q.quantity == column) {
          if (q.has_scatter() && q.seed_scatter > 0)
            std::snprintf(cell, sizeof cell, "%.4g (%+.2f sd)", q.value, q.difference / q.seed_scatter);
          else
            std::snprintf(cell, sizeof cell, "%.4g (%+.3g)", q.value, q.difference);
        }
      std::fprintf(out, " %24s", cell);
    }
    if (!o.scatter.empty()) std::fprintf(out, " %12.4g", sd);
    std::fprintf(out, "\n");
  }

  json records = json::array();
  for (const auto& r : runs) {
    const std::size_t compared = r.with_scatter(), outside = r.outside();
    const double rms = r.rms_scaled_difference();
    if (!o.scatter.empty())
      std::fprintf(out,
                   "%s: %zu of %zu differences within the seed scatter; rms difference %.2f seed scatters "
                   "(independent realisations: ~1.41)\n",
                   r.run.c_str(), compared - outside, compared, rms);
    json q = json::array();
    for (const auto& d : r.quantities)
      q.push_back({{"quantity", d.quantity},
                   {"value", d.value},
                   {"reference", d.reference},
                   {"difference", d.difference},
                   {"seed_scatter", finite_or_null(d.seed_scatter)},
                   {"within", d.has_scatter() ? json(d.within()) : json(nullptr)}});
    records.push_back({{"run", r.run},
                       {"reference", reference},
                       {"compared_with_scatter", compared},
                       {"outside_scatter", outside},
                       {"rms_scaled_difference", finite_or_null(rms)},
                       {"quantities", q}});
  }
  write_json(o.json, json{{"suite", o.dir}, {"reference", reference}, {"scatter", o.scatter}, {"runs", records}});
  return 0;
}

}  // namespace gcstream::cli
