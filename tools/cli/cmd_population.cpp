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

#include "analysis/population_report.h"
#include "cli/commands.h"
#include "cli/json_output.h"
#include "cli/python_scripts.h"

namespace gcstream::cli {
namespace {

namespace fs = std::filesystem;
using namespace gcstream::analysis;

struct PopulationCommand {
  std::string input;
  PopulationOptions fit;  // analysis/population_report.h
  std::string json, plot, python, scripts;
};

// The runs of a group without a value of `column`, named in the table.
void print_without_value(const Group& g, const std::string& column, std::FILE* table) {
  if (g.without_value.empty()) return;
  std::string names;
  for (const auto& n : g.without_value) names += (names.empty() ? "" : ", ") + n;
  std::fprintf(table, "%s: %zu without %s (no stream, or not finished) left out: %s\n", g.name.c_str(), g.without_value.size(),
               column.c_str(), names.c_str());
}

// A group's line in the table: the sampler's summary, the grid's beside it, tau and the
// acceptance (a warning on stderr for a chain shorter than 50 tau), its seeds; or why it
// was left out.
void print_entry(const PopulationEntry& e, std::FILE* table) {
  const Group& g = e.group;
  if (!e.record) {
    print_without_value(g, e.column, table);
    return;
  }
  const nlohmann::json& r = *e.record;
  if (r["skipped"] == true) {
    std::fprintf(table, "%-12s %-10s %4zu  left out: %s\n", g.name.c_str(), e.statistic.c_str(), g.m.size(),
                 r["reason"].get<std::string>().c_str());
    return;
  }
  const nlohmann::json& s = r["sampler"];
  auto num = [](const nlohmann::json& v) { return v.get<double>(); };
  const double tau = std::max(num(s["tau_mean"]), num(s["tau_dispersion"]));
  if (!s["long_enough"].get<bool>())
    std::fprintf(stderr,
                 "gcstream: warning: %s %s: %zu steps after burn-in are fewer than 50 autocorrelation times (tau = %.0f); "
                 "raise --steps\n",
                 g.name.c_str(), e.statistic.c_str(), s["steps_after_burn_in"].get<std::size_t>(), tau);
  char mean[80], disp[80];
  std::snprintf(mean, sizeof mean, "%.4g [%.4g, %.4g]", num(r["mean_median"]), num(r["mean_p16"]), num(r["mean_p84"]));
  std::snprintf(disp, sizeof disp, "%.4g [%.4g, %.4g]", num(r["dispersion_median"]), num(r["dispersion_p16"]),
                num(r["dispersion_p84"]));
  std::fprintf(table, "%-12s %-10s %4zu  %-28s %-28s grid %-9.4g %-9.4g tau %5.1f  acc %.2f\n", g.name.c_str(),
               e.statistic.c_str(), g.m.size(), mean, disp, num(r["grid"]["mean_median"]),
               num(r["grid"]["dispersion_median"]), tau, num(s["acceptance"]));
  for (const auto& p : g.seeds)
    std::fprintf(table, "%s %s: %zu seeds of %s: mean %.4g +- %.3g, scatter between seeds %.3g\n", g.name.c_str(),
                 e.column.c_str(), p.summary.n, p.point.empty() ? "one grid point" : p.point.c_str(), p.summary.mean,
                 p.summary.mean_err, p.summary.scatter);
}

void draw_figure(const PopulationCommand& c, const nlohmann::json& records, const nlohmann::json& points) {
  fs::create_directories(c.plot);
  nlohmann::json doc = {{"group_by", c.fit.group_by}, {"segment_deg", c.fit.segment_deg}, {"points", points}, {"records", nlohmann::json::array()}};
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
  if (!(c.fit.segment_deg > 0)) throw std::runtime_error("--segment-deg must be positive");
  const auto table_file = read_csv(population_results_path(c.input));
  std::FILE* table = table_stream(c.json);
  std::fprintf(table, "%-12s %-10s %4s  %-28s %-28s grid <x>  sigma_x   (sampler: tau [steps], acceptance)\n",
               c.fit.group_by.c_str(), "statistic", "n", "<x> median [p16, p84]", "sigma_x median [p16, p84]");
  const auto report = population_report(table_file, c.fit, [table](const PopulationEntry& e) { print_entry(e, table); });
  if (!c.plot.empty()) draw_figure(c, report.records, report.points);
  return report.records;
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
  sub->add_option("--group-by", c->fit.group_by, "Column that names the group of each run (default model)");
  sub->add_option("--segment-deg", c->fit.segment_deg, "Segment length of the statistics: columns w_pc_<L>deg, ... (default 5: w_pc, ...)");
  sub->add_option("--statistics", c->fit.statistics, "Statistics to fit (default w_pc,sigma_lz,sigma_vlos)")->delimiter(',');
  sub->add_option("--prior", c->fit.prior, "Prior of sigma_x > 0: flat (default) or jeffreys (sigma_x sqrt(2 sum 1/s_i^4))")
      ->check(CLI::IsMember({"flat", "jeffreys"}));
  sub->add_option("--seed-scatter", c->fit.seeds,
                  "Runs that differ only in Seed:value: intrinsic (default; each run is a stream, the scatter between "
                  "seeds part of sigma_x) or separate (each grid point's mean is one stream; the scatter reported apart)")
      ->check(CLI::IsMember({"intrinsic", "separate"}));
  sub->add_option("--walkers", c->fit.sampler.walkers, "Ensemble sampler walkers (default 32)")->check(CLI::Range(4, 100000));
  sub->add_option("--steps", c->fit.sampler.steps, "Steps per walker, the first quarter burn-in (default 3000)")->check(CLI::Range(100, 100000000));
  sub->add_option("--seed", c->fit.sampler.seed, "Sampler seed (default 1)");
  sub->add_option("--samples", c->fit.sampler.max_samples, "Thinned posterior samples kept per fit in the JSON (default 2000)")
      ->check(CLI::Range(1, 1000000));
  sub->add_option("--grid-cells", c->fit.grid_cells, "Cells per axis of the reference grid (default 200)")->check(CLI::Range(20, 4000));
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
