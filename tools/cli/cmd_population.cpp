// gcstream population RESULTS.csv|SUITE_DIR: the eq. 1 fit (mean <x> and intrinsic
// dispersion sigma_x) of w, sigma_Lz and sigma_vlos per group of a results table, by the
// ensemble sampler and on the reference grid; with --plot, the comparison figure. Groups
// of fewer than 3 streams (a suite not yet finished) are left out and named.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "analysis/population.h"
#include "analysis/population_classify.h"
#include "analysis/population_sampler.h"
#include "analysis/population_table.h"
#include "cli/seed_point_json.h"
#include "cli/commands.h"
#include "cli/json_output.h"
#include "cli/python_scripts.h"

namespace gcstream::cli {
namespace {

namespace fs = std::filesystem;
using namespace gcstream::analysis;

struct PopulationCommand {
  std::string input;
  std::string group_by = "model";
  double segment_deg = 5;
  std::vector<std::string> statistics = population_statistics();
  std::string prior = "flat";
  std::string seeds = "intrinsic";
  SamplerOptions sampler;
  std::size_t grid_cells = 200;
  std::string json, plot, python, scripts;
};

std::string results_path(const std::string& input) {
  if (!fs::is_directory(input)) return input;
  const fs::path csv = fs::path(input) / "results.csv";
  if (!fs::exists(csv)) throw std::runtime_error(input + ": no results.csv in this suite directory (run gcstream suite collect)");
  return csv.string();
}

nlohmann::json interval_json(const PosteriorSummary& s) {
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
nlohmann::json fit_group(const Group& g, const std::string& statistic, const std::string& column,
                         const PopulationCommand& c, std::FILE* table) {
  SamplerOptions so = c.sampler;
  so.prior = parse_dispersion_prior(c.prior);
  GridOptions go;
  go.prior = so.prior;
  go.cells = c.grid_cells;
  const auto [grid, s] = fit_posterior(g, statistic, so, go);
  const double tau = std::max(s.tau_mean, s.tau_dispersion);
  if (!s.long_enough)
    std::fprintf(stderr,
                 "gcstream: warning: %s %s: %zu steps after burn-in are fewer than 50 autocorrelation times (tau = %.0f); "
                 "raise --steps\n",
                 g.name.c_str(), statistic.c_str(), s.steps_kept, tau);
  char mean[80], disp[80];
  std::snprintf(mean, sizeof mean, "%.4g [%.4g, %.4g]", s.summary.mean.median, s.summary.mean.p16, s.summary.mean.p84);
  std::snprintf(disp, sizeof disp, "%.4g [%.4g, %.4g]", s.summary.dispersion.median, s.summary.dispersion.p16,
                s.summary.dispersion.p84);
  std::fprintf(table, "%-12s %-10s %4zu  %-28s %-28s grid %-9.4g %-9.4g tau %5.1f  acc %.2f\n", g.name.c_str(),
               statistic.c_str(), g.m.size(), mean, disp, grid.summary.mean.median, grid.summary.dispersion.median, tau,
               s.acceptance);
  nlohmann::json r = {{"group", g.name}, {"statistic", statistic}, {"column", column}, {"n", g.m.size()}, {"skipped", false}};
  r.update(interval_json(s.summary));
  r["prior"] = c.prior;
  r["segment_deg"] = c.segment_deg;
  r["seed_handling"] = c.seeds;
  r["seed_points"] = nlohmann::json::array();
  for (const auto& p : g.seeds)
    r["seed_points"].push_back(seed_point_json(p, true));
  r["seed_scatter"] = g.seeds.empty() ? nlohmann::json(nullptr) : nlohmann::json(pooled_seed_scatter(g.seeds));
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

// A group too small to fit: a line in the table and a record without a fit, so that the
// JSON names it too (classify passes over it).
nlohmann::json skipped_group(const SkippedGroup& sk, const std::string& statistic, const std::string& column, std::FILE* table) {
  const Group& g = sk.group;
  std::fprintf(table, "%-12s %-10s %4zu  left out: %s\n", g.name.c_str(), statistic.c_str(), g.m.size(), sk.reason.c_str());
  return {{"group", g.name}, {"statistic", statistic}, {"column", column}, {"n", g.m.size()},
          {"skipped", true},  {"reason", sk.reason},       {"without_value", g.without_value}};
}

// The runs of a group without a value of `column`, named in the table.
void print_without_value(const Group& g, const std::string& column, std::FILE* table) {
  if (g.without_value.empty()) return;
  std::string names;
  for (const auto& n : g.without_value) names += (names.empty() ? "" : ", ") + n;
  std::fprintf(table, "%s: %zu without %s (no stream, or not finished) left out: %s\n", g.name.c_str(), g.without_value.size(),
               column.c_str(), names.c_str());
}

void draw_figure(const PopulationCommand& c, const nlohmann::json& records, const nlohmann::json& points) {
  fs::create_directories(c.plot);
  nlohmann::json doc = {{"group_by", c.group_by}, {"segment_deg", c.segment_deg}, {"points", points}, {"records", nlohmann::json::array()}};
  for (auto r : records) {
    if (r["skipped"] == true) continue;
    r.erase("samples");
    doc["records"].push_back(r);
  }
  const std::string data = (fs::path(c.plot) / "population_plot.json").string();
  const std::string png = (fs::path(c.plot) / "population_comparison.png").string();
  write_json(data, doc);
  const std::string cmd =
      quote(python_interpreter(c.python)) + " " + quote(scripts_dir(c.scripts) + "/plot_population.py") + " " + quote(data) + " " + quote(png);
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("plot script failed: " + cmd);
  std::fprintf(table_stream(c.json), "figure %s\n", png.c_str());
}

nlohmann::json run_population(const PopulationCommand& c) {
  if (!(c.segment_deg > 0)) throw std::runtime_error("--segment-deg must be positive");
  const auto table_file = read_csv(results_path(c.input));
  std::FILE* table = table_stream(c.json);
  std::fprintf(table, "%-12s %-10s %4s  %-28s %-28s grid <x>  sigma_x   (sampler: tau [steps], acceptance)\n",
               c.group_by.c_str(), "statistic", "n", "<x> median [p16, p84]", "sigma_x median [p16, p84]");
  nlohmann::json records = nlohmann::json::array(), points = nlohmann::json::array();
  for (const auto& statistic : c.statistics) {
    const auto& known = population_statistics();
    if (std::find(known.begin(), known.end(), statistic) == known.end())
      throw std::runtime_error("unknown statistic '" + statistic + "' (w_pc, sigma_lz or sigma_vlos)");
    const std::string column = statistic_column(table_file, statistic, c.segment_deg);
    const auto grouping = group_streams(table_file, c.group_by, column, parse_seed_handling(c.seeds));
    for (const auto& g : grouping.groups) {
      print_without_value(g, column, table);
      records.push_back(fit_group(g, statistic, column, c, table));
      for (const auto& p : g.seeds)
        std::fprintf(table, "%s %s: %zu seeds of %s: mean %.4g +- %.3g, scatter between seeds %.3g\n", g.name.c_str(),
                     column.c_str(), p.summary.n, p.point.empty() ? "one grid point" : p.point.c_str(), p.summary.mean,
                     p.summary.mean_err, p.summary.scatter);
      points.push_back({{"group", g.name}, {"statistic", statistic}, {"name", g.stream_names}, {"value", g.m.x}, {"err", g.m.err}});
    }
    for (const auto& sk : grouping.skipped) {
      print_without_value(sk.group, column, table);
      records.push_back(skipped_group(sk, statistic, column, table));
    }
  }
  if (!c.plot.empty()) draw_figure(c, records, points);
  return records;
}

}  // namespace

Action add_population_command(CLI::App& app) {
  const auto [sub, c] = add_subcommand<PopulationCommand>(app, "population",
      "Eq. 1 population fit (mean and intrinsic dispersion of w, sigma_Lz, sigma_vlos) per group "
      "of a results table, by an ensemble sampler and on a grid");
  sub->add_option("results", c->input,
                  "RESULTS.csv (columns name, the group column, w_pc, w_pc_err, sigma_lz, sigma_lz_err, sigma_vlos, "
                  "sigma_vlos_err; _10deg-style suffixes for other segment lengths) or SUITE_DIR (its results.csv)")
      ->required();
  sub->add_option("--group-by", c->group_by, "Column that names the group of each run (default model)");
  sub->add_option("--segment-deg", c->segment_deg, "Segment length of the statistics: columns w_pc_<L>deg, ... (default 5: w_pc, ...)");
  sub->add_option("--statistics", c->statistics, "Statistics to fit (default w_pc,sigma_lz,sigma_vlos)")->delimiter(',');
  sub->add_option("--prior", c->prior, "Prior of sigma_x > 0: flat (default) or jeffreys (sigma_x sqrt(2 sum 1/s_i^4))")
      ->check(CLI::IsMember({"flat", "jeffreys"}));
  sub->add_option("--seed-scatter", c->seeds,
                  "Runs that differ only in Seed:value: intrinsic (default; each run is a stream, the scatter between "
                  "seeds part of sigma_x) or separate (each grid point's mean is one stream; the scatter reported apart)")
      ->check(CLI::IsMember({"intrinsic", "separate"}));
  sub->add_option("--walkers", c->sampler.walkers, "Ensemble sampler walkers (default 32)")->check(CLI::Range(4, 100000));
  sub->add_option("--steps", c->sampler.steps, "Steps per walker, the first quarter burn-in (default 3000)")->check(CLI::Range(100, 100000000));
  sub->add_option("--seed", c->sampler.seed, "Sampler seed (default 1)");
  sub->add_option("--samples", c->sampler.max_samples, "Thinned posterior samples kept per fit in the JSON (default 2000)")
      ->check(CLI::Range(1, 1000000));
  sub->add_option("--grid-cells", c->grid_cells, "Cells per axis of the reference grid (default 200)")->check(CLI::Range(20, 4000));
  add_json_option(sub, c->json,
                  "one record per group and statistic (group, statistic, n, skipped, mean_median, mean_p16, mean_p84, "
                  "dispersion_median, dispersion_p16, dispersion_p84, grid, sampler, samples, seed_handling, "
                  "seed_points, seed_scatter); a group of fewer than 3 streams is left out, its record "
                  "skipped: true with n, reason and without_value");
  sub->add_option("--plot", c->plot, "Write the comparison figure population_comparison.png (and its data) to DIR");
  sub->add_option("--python", c->python, "Python 3 with matplotlib and numpy (default /usr/bin/python3)");
  sub->add_option("--scripts", c->scripts, "Folder of plot_population.py (default: this source tree's tools/)");
  return reporting(c, &PopulationCommand::json, run_population);
}

}  // namespace gcstream::cli
