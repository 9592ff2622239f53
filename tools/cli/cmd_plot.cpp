// gcstream plot RUN_DIR: analyses the run (as gcstream analyze does) into
// RUN_DIR/figures/analysis.json and stream.json, then runs the tools/plot_*.py scripts
// on them and on diagnostics.csv, writing PNG files next to them.
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "cli/commands.h"
#include "cli/json_output.h"
#include "cli/plot_figures.h"
#include "cli/python_scripts.h"
#include "io/run_directory.h"

namespace gcstream::cli {
namespace {

namespace fs = std::filesystem;

struct Job {
  std::string script;
  std::vector<std::string> args, pngs;
};

int run_plot(const FigureRequest& request) {
  const auto figures = write_figures(request, stdout);
  std::printf("figures in %s\n", figures.folder.c_str());
  return figures.failed.empty() ? 0 : 1;
}

}  // namespace

Figures write_figures(const FigureRequest& c, std::FILE* table) {
  if (!fs::is_directory(c.analysis.input)) throw std::runtime_error(c.analysis.input + ": not a run directory");
  const io::RunDirectory run(c.analysis.input);
  const fs::path out = c.out.empty() ? fs::path(run.figures()) : fs::path(c.out);
  fs::create_directories(out);
  const std::string scripts = scripts_dir(c.scripts);
  const std::string python = python_interpreter(c.python);
  const auto result = run_analysis(c.analysis, table);
  const std::string report = (out / "analysis.json").string(), points = (out / "stream.json").string();
  write_json(report, result.report);
  write_json(points, result.points);
  auto png = [&](const char* name) { return (out / name).string(); };
  const fs::path csv = run.diagnostics();
  std::vector<Job> jobs = {
      {"plot_stream.py", {points}, {png("stream_phi1_phi2.png")}},
      {"plot_profiles.py", {report}, {png("transverse_profiles.png"), png("counts_phi1.png")}},
      {"plot_time_series.py", {report}, {png("statistics_vs_time.png")}}};
  if (fs::exists(csv)) jobs.push_back({"plot_diagnostics.py", {csv.string()}, {png("diagnostics.png")}});
  Figures figures;
  figures.folder = out.string();
  for (const auto& job : jobs) {
    std::string cmd = quote(python) + " " + quote(scripts + "/" + job.script);
    for (const auto& a : job.args) cmd += " " + quote(a);
    for (const auto& p : job.pngs) cmd += " " + quote(p);
    if (std::system(cmd.c_str()) != 0) {
      std::fprintf(stderr, "gcstream: plot script failed: %s\n", cmd.c_str());
      figures.failed.push_back(job.script);
    } else {
      figures.pngs.insert(figures.pngs.end(), job.pngs.begin(), job.pngs.end());
    }
  }
  return figures;
}

Action add_plot_command(CLI::App& app) {
  auto c = std::make_shared<FigureRequest>();
  auto* sub = app.add_subcommand("plot", "Analyse a run directory and draw its figures (PNG) with tools/plot_*.py");
  sub->add_option("run_dir", c->analysis.input, "RUN_DIR of gcstream run")->required();
  add_analyze_options(sub, c->analysis);
  sub->add_option("--out", c->out, "Folder of the figures and JSON (default RUN_DIR/figures)");
  sub->add_option("--python", c->python, "Python 3 with matplotlib and numpy (default /usr/bin/python3)");
  sub->add_option("--scripts", c->scripts, "Folder of the plot_*.py scripts (default: this source tree's tools/)");
  return [c] { return run_plot(*c); };
}

}  // namespace gcstream::cli
