#include "analysis/population_report.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "analysis/population.h"
#include "analysis/report_json.h"

namespace gcstream::analysis {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json interval_json(const PosteriorSummary& s) {
  return {{"mean_median", s.mean.median},          {"mean_p16", s.mean.p16},
          {"mean_p84", s.mean.p84},                {"dispersion_median", s.dispersion.median},
          {"dispersion_p16", s.dispersion.p16},    {"dispersion_p84", s.dispersion.p84}};
}

// The grid, and the sampler started at the grid's estimate; an error names the group.
std::pair<PosteriorGrid, SamplerResult> fit_posterior(const Group& g, const std::string& statistic, const SamplerOptions& so,
                                                     const GridOptions& go) {
  try {
    auto grid = posterior_grid(g.m, go);
    auto s = sample_posterior(g.m, so, grid.summary);
    return {std::move(grid), std::move(s)};
  } catch (const std::exception& e) {
    throw std::runtime_error("group '" + g.name + "' " + statistic + ": " + e.what());
  }
}

// The fit of one group and statistic: the sampler's summary as the headline (the paper's
// method), the grid's beside it, the diagnostics and thinned samples for classify.
json fit_group(const Group& g, const std::string& statistic, const std::string& column, const PopulationOptions& o) {
  SamplerOptions so = o.sampler;
  so.prior = parse_dispersion_prior(o.prior);
  GridOptions go;
  go.prior = so.prior;
  go.cells = o.grid_cells;
  const auto [grid, s] = fit_posterior(g, statistic, so, go);
  json r = {{"group", g.name}, {"statistic", statistic}, {"column", column}, {"n", g.m.size()}, {"skipped", false}};
  r.update(interval_json(s.summary));
  r["prior"] = o.prior;
  r["segment_deg"] = o.segment_deg;
  r["seed_handling"] = o.seeds;
  r["seed_points"] = json::array();
  for (const auto& p : g.seeds) r["seed_points"].push_back(seed_point_json(p, true));
  r["seed_scatter"] = g.seeds.empty() ? json(nullptr) : json(pooled_seed_scatter(g.seeds));
  r["grid"] = interval_json(grid.summary);
  r["grid"]["cells"] = grid.cells;
  r["sampler"] = {{"walkers", so.walkers},
                  {"steps", so.steps},
                  {"steps_after_burn_in", s.steps_kept},
                  {"seed", so.seed},
                  {"acceptance", s.acceptance},
                  {"tau_mean", s.tau_mean},
                  {"tau_dispersion", s.tau_dispersion},
                  {"effective_samples", s.effective_samples},
                  {"long_enough", s.long_enough}};
  r["samples"] = {{"mean", s.mean_samples}, {"dispersion", s.dispersion_samples}};
  return r;
}

// A group too small to fit: a record without a fit, so that the JSON names it too
// (classify passes over it).
json skipped_group(const SkippedGroup& sk, const std::string& statistic, const std::string& column) {
  const Group& g = sk.group;
  return {{"group", g.name}, {"statistic", statistic}, {"column", column}, {"n", g.m.size()},
          {"skipped", true},  {"reason", sk.reason},       {"without_value", g.without_value}};
}

}  // namespace

std::string population_results_path(const std::string& input) {
  if (!fs::is_directory(input)) return input;
  const fs::path csv = fs::path(input) / "results.csv";
  if (!fs::exists(csv)) throw std::runtime_error(input + ": no results.csv in this suite directory (run gcstream suite collect)");
  return csv.string();
}

PopulationReport population_report(const CsvTable& t, const PopulationOptions& o,
                                   const std::function<void(const PopulationEntry&)>& each) {
  if (!(o.segment_deg > 0)) throw std::runtime_error("the segment length must be positive");
  PopulationReport report;
  for (const auto& statistic : o.statistics) {
    const auto& known = population_statistics();
    if (std::find(known.begin(), known.end(), statistic) == known.end())
      throw std::runtime_error("unknown statistic '" + statistic + "' (w_pc, sigma_lz or sigma_vlos)");
    const std::string column = statistic_column(t, statistic, o.segment_deg);
    const auto grouping = group_streams(t, o.group_by, column, parse_seed_handling(o.seeds));
    const auto points_of = [&](const Group& g) {
      return json{{"group", g.name}, {"statistic", statistic}, {"name", g.stream_names}, {"value", g.m.x}, {"err", g.m.err}};
    };
    for (const auto& g : grouping.groups) {
      if (each) each({g, statistic, column, nullptr});
      report.records.push_back(fit_group(g, statistic, column, o));
      if (each) each({g, statistic, column, &report.records.back()});
      report.points.push_back(points_of(g));
    }
    for (const auto& sk : grouping.skipped) {
      if (each) each({sk.group, statistic, column, nullptr});
      report.records.push_back(skipped_group(sk, statistic, column));
      if (each) each({sk.group, statistic, column, &report.records.back()});
      report.points.push_back(points_of(sk.group));  // its runs are drawn too, unfitted
    }
  }
  return report;
}

}  // namespace gcstream::analysis
