// gcstream plot RUN_DIR: analyses the run (as gcstream analyze does) into
// RUN_DIR/figures/analysis.json and stream.json, then runs the tools/plot_*.py scripts
// on them and on diagnostics.csv, writing PNG files next to them.
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "cli/analyze_report.h"
#include "cli/commands.h"
#include "cli/json_output.h"
#include "cli/python_scripts.h"

namespace gcstream::cli {
namespace {

namespace fs = std::filesystem;

struct PlotCommand {
  AnalyzeOptions analysis;
  std::string out;      // default RUN_DIR/figures
  std::string python;   // default /usr/bin/python3 (Debian's, which has matplotlib and h5py)
  std::string scripts;  // default: the tools/ folder of this source tree
};

int run_plot(PlotCommand c) {
  if (!fs::is_directory(c.analysis.input)) throw std::runtime_error(c.analysis.input + ": not a run directory");
  const fs::path out = c.out.empty() ? fs::path(c.analysis.input) / "figures" : fs::path(c.out);
  fs::create_directories(out);
  const std::string scripts = scripts_dir(c.scripts);
  const std::string python = python_interpreter(c.python);
  const auto result = run_analysis(c.analysis, stdout);
  const std::string report = (out / "analysis.json").string(), points = (out / "stream.json").string();
  write_json(report, result.report);
  write_json(points, result.points);
  const fs::path csv = fs::path(c.analysis.input) / "diagnostics.csv";
  std::vector<std::string> jobs = {
      "plot_stream.py " + quote(points) + " " + quote((out / "stream_phi1_phi2.png").string()),
      "plot_profiles.py " + quote(report) + " " + quote((out / "transverse_profiles.png").string()) + " " +
          quote((out / "counts_phi1.png").string()),
      "plot_time_series.py " + quote(report) + " " + quote((out / "statistics_vs_time.png").string())};
  if (fs::exists(csv)) jobs.push_back("plot_diagnostics.py " + quote(csv.string()) + " " + quote((out / "diagnostics.png").string()));
  int failures = 0;
  for (const auto& job : jobs) {
    const std::string cmd = quote(python) + " " + quote(scripts) + "/" + job;
    if (std::system(cmd.c_str()) != 0) {
      std::fprintf(stderr, "gcstream: plot script failed: %s\n", cmd.c_str());
      ++failures;
    }
  }
  std::printf("figures in %s\n", out.c_str());
  return failures ? 1 : 0;
}

}  // namespace

Action add_plot_command(CLI::App& app) {
  auto c = std::make_shared<PlotCommand>();
  auto* sub = app.add_subcommand("plot", "Analyse a run directory and draw its figures (PNG) with tools/plot_*.py");
  sub->add_option("run_dir", c->analysis.input, "RUN_DIR of gcstream run")->required();
  add_analyze_options(sub, c->analysis);
  sub->add_option("--out", c->out, "Folder of the figures and JSON (default RUN_DIR/figures)");
  sub->add_option("--python", c->python, "Python 3 with matplotlib and numpy (default /usr/bin/python3)");
  sub->add_option("--scripts", c->scripts, "Folder of the plot_*.py scripts (default: this source tree's tools/)");
  return [c] { return run_plot(*c); };
}

}  // namespace gcstream::cli
