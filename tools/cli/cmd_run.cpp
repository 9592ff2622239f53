// gcstream run [CONFIG] [-P Section:key=value ...] [--device D] [--out DIR] [--restart DIR]
// With no config: the built-in main job (config::RunConfig::quick_demo), which ends with the
// stream statistics, the figures of `gcstream plot` and what to run next.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <utility>
#include <vector>

#include "cli/analyze_report.h"
#include "cli/commands.h"
#include "cli/json_output.h"
#include "cli/plot_figures.h"
#include "io/run_directory.h"
#include "run/driver.h"

namespace gcstream::cli {
namespace {

// The block steps held at the end, longest first: [{"dt_myr", "particles"}].
nlohmann::json steps_at_end_json(const run::RunSummary& s) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& [dt_myr, n] : s.steps_at_end) j.push_back({{"dt_myr", dt_myr}, {"particles", n}});
  return j;
}

namespace fs = std::filesystem;

struct RunOptions {
  run::RunRequest request;
  std::string json;
  bool plot = false, no_plot = false;  // default: figures for the built-in main job only
  const CLI::App* app = nullptr;       // for the program's name and its subcommands
};

// The program as it was called (build/tools/gcstream), for commands to copy.
std::string program(const CLI::App& app) { return app.get_name().empty() ? "gcstream" : app.get_name(); }

bool has_command(const CLI::App& app, const std::string& name) {
  for (const auto* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (sub->get_name() == name) return true;
  return false;
}

// What a new user can do next, with the commands of this build (a command that is not
// built in is not advertised).
void print_next_steps(std::FILE* out, const CLI::App& app, const std::string& dir) {
  const std::string g = program(app);
  std::vector<std::pair<std::string, std::string>> steps = {
      {g + " plot " + dir + " --segment-deg 5,10,20", "the figures again, for three segment lengths"},
      {g + " analyze " + dir, "every snapshot's statistics and their trends in time"},
      {g + " run examples/SCo.yaml", "a GC accreted in a cored subhalo (1.4e5 particles, ~10-12 min on 2 cores)"},
      {g + " run examples/SCu.yaml", "the same in a cuspy subhalo (~8-10 min; examples/README.md lists all)"}};
  if (has_command(app, "suite")) {
    steps.push_back({g + " suite plan examples/suites/paper-table1.yaml --out SUITE", "the paper's grid of runs"});
    steps.push_back({g + " suite run SUITE", "... run here (suite submit: on a Slurm cluster)"});
    steps.push_back({g + " suite collect SUITE", "... their statistics in one table (suite status: how far)"});
  }
  if (has_command(app, "population"))
    steps.push_back({g + " population SUITE", "each model's mean and intrinsic dispersion (eq. 1)"});
  if (has_command(app, "classify"))
    steps.push_back({g + " classify --w 60+-10 --sigma-lz 12+-3 --sigma-vlos 1+-0.3", "a stream's origin: in situ, cored or cuspy"});
  std::size_t width = 0;
  for (const auto& s : steps) width = std::max(width, s.first.size());
  std::fprintf(out, "next:\n");
  for (const auto& s : steps) std::fprintf(out, "  %-*s  %s\n", static_cast<int>(width), s.first.c_str(), s.second.c_str());
}

// The statistics of the last snapshot (as `gcstream analyze SNAPSHOT` prints them).
nlohmann::json final_statistics(const run::RunSummary& s, std::FILE* out) {
  AnalyzeOptions a;
  a.input = io::RunDirectory(s.directory).snapshot(s.snapshots - 1);
  std::fprintf(out, "stream statistics of %s (gcstream analyze; %s for the whole run):\n", a.input.c_str(),
               ("gcstream analyze " + s.directory).c_str());
  try {
    return run_analysis(a, out).report;
  } catch (const std::exception& e) {
    std::fprintf(out, "  no statistics: %s\n", e.what());
    return nullptr;
  }
}

// The figures of `gcstream plot` in RUN_DIR/figures; the analysis table of every
// snapshot goes to figures/analysis.txt rather than the terminal.
nlohmann::json figures_of(const std::string& dir, std::FILE* out) {
  FigureRequest f;
  f.analysis.input = dir;
  try {
    const io::RunDirectory run(dir);
    fs::create_directories(run.figures());
    const std::string table_path = (fs::path(run.figures()) / "analysis.txt").string();
    std::FILE* table = std::fopen(table_path.c_str(), "w");
    if (!table) throw std::runtime_error("cannot write " + table_path);
    Figures figs;
    try {
      figs = write_figures(f, table);
    } catch (...) {
      std::fclose(table);
      throw;
    }
    std::fclose(table);
    std::fprintf(out, "figures (gcstream plot %s) in %s/:", dir.c_str(), figs.folder.c_str());
    for (const auto& p : figs.pngs) std::fprintf(out, " %s", fs::path(p).filename().c_str());
    std::fprintf(out, "%s\n", figs.failed.empty() ? "" : "  (some plot scripts failed, see above)");
    return {{"folder", figs.folder}, {"pngs", figs.pngs}, {"failed", figs.failed}};
  } catch (const std::exception& e) {
    std::fprintf(out, "no figures: %s\n", e.what());
    return nullptr;
  }
}

// Exit statuses of `gcstream run` (a contract with suites and batch scripts): 0 done
// (t_end reached, or a restart of a run already done), 1 failed (the one-line error;
// main prints it), 75 (EX_TEMPFAIL) interrupted with a checkpoint to continue from.
constexpr int exit_interrupted = 75;

double full_evaluations_per_step(const run::RunSummary& s) {
  if (s.steps_run <= 0 || s.particles == 0) return 0;
  return static_cast<double>(s.force_evaluations) / (static_cast<double>(s.particles) * s.steps_run);
}

// The step loop's time outside self-gravity, the host field, observing and checkpoints:
// drifts, kicks and step choices.
double other_seconds(const run::RunSummary& s) {
  const ForceTimes& f = s.force_times;
  return s.loop_seconds - f.full - f.subsets - f.external - s.observing_seconds - s.checkpoint_seconds;
}

// Where the step loop's wall time went.
nlohmann::json time_split(const run::RunSummary& s) {
  const ForceTimes& f = s.force_times;
  return {{"loop_s", s.loop_seconds},           {"self_gravity_full_s", f.full},
          {"full_evaluations", f.full_calls},   {"self_gravity_subsets_s", f.subsets},
          {"subset_evaluations", f.subset_calls}, {"host_field_s", f.external},
          {"observing_s", s.observing_seconds}, {"checkpoints_s", s.checkpoint_seconds},
          {"other_s", other_seconds(s)}};
}

void print_time_split(std::FILE* out, const run::RunSummary& s) {
  const ForceTimes& f = s.force_times;
  const auto each_ms = [](double seconds, std::uint64_t calls) { return calls > 0 ? 1e3 * seconds / calls : 0.0; };
  std::fprintf(out,
               "time: %.1f s in the step loop: self-gravity of all particles %.1f s (%llu evaluations, %.1f ms each), "
               "of active subsets %.1f s (%llu, %.1f ms each); host field %.1f s; diagnostics and snapshots %.1f s; "
               "checkpoints %.1f s; drifts, kicks and step choices %.1f s\n",
               s.loop_seconds, f.full, static_cast<unsigned long long>(f.full_calls), each_ms(f.full, f.full_calls),
               f.subsets, static_cast<unsigned long long>(f.subset_calls), each_ms(f.subsets, f.subset_calls),
               f.external, s.observing_seconds, s.checkpoint_seconds, other_seconds(s));
}

int run_command(const RunOptions& o) {
  std::FILE* out = table_stream(o.json);
  run::RunRequest request = o.request;
  request.log = out;
  const bool main_job = request.config_path.empty() && request.restart_dir.empty();
  const bool plot = o.plot || (main_job && !o.no_plot);
  const auto s = run::RunDriver(request).run();
  const bool interrupted = s.end == run::RunEnd::interrupted;
  if (s.end == run::RunEnd::already_done) {
    write_json(o.json, {{"directory", s.directory}, {"t_end_gyr", s.t_end_gyr}, {"steps", s.steps}, {"already_done", true}});
    return 0;
  }
  if (interrupted) {
    const char* why = s.stop_reason == "stop_file" ? "the stop file" : s.stop_reason == "max_run_time" ? "Output:max_run_time" : "a signal";
    std::fprintf(out, "stopped at t = %.4f Gyr after %s; checkpoint written. Continue with: gcstream run --restart %s\n",
                 s.t_end_gyr, why, s.directory.c_str());
  } else
    std::fprintf(out, "done: %zu particles to t = %.4f Gyr in %ld steps, %.1f s; energy drift %.2e; %zu snapshots, "
                 "diagnostics.csv and used_parameters.yaml in %s\n",
                 s.particles, s.t_end_gyr, s.steps, s.wall_seconds, s.energy_drift, s.snapshots, s.directory.c_str());
  // Where the time went: block substeps and forces per step, in full evaluations.
  const double per_step = full_evaluations_per_step(s);
  if (s.steps_run > 0)
    std::fprintf(out, "force work: %llu substeps, %.3g particle forces (%.2f full evaluations per step of dt_max)\n",
                 static_cast<unsigned long long>(s.substeps), static_cast<double>(s.force_evaluations), per_step);
  if (s.steps_run > 0 && s.steps_at_end.size() > 1) {
    std::fprintf(out, "steps at the end:");
    for (const auto& [dt_myr, n] : s.steps_at_end)
      std::fprintf(out, " %.4g Myr %.1f%%", dt_myr, 100.0 * static_cast<double>(n) / static_cast<double>(s.particles));
    std::fprintf(out, "\n");
  }
  if (s.steps_run > 0) print_time_split(out, s);
  // The run ends with the stream statistics of its last snapshot (gcstream analyze).
  nlohmann::json stats, figures;
  if (!interrupted && s.snapshots > 0) {
    stats = final_statistics(s, out);
    if (plot) figures = figures_of(s.directory, out);
    else std::fprintf(out, "figures: %s plot %s\n", program(*o.app).c_str(), s.directory.c_str());
    if (main_job) print_next_steps(out, *o.app, s.directory);
  }
  write_json(o.json, {{"directory", s.directory},
                      {"analysis", stats},
                      {"figures", figures},
                      {"particles", s.particles},
                      {"t_end_gyr", s.t_end_gyr},
                      {"steps", s.steps},
                      {"wall_seconds", s.wall_seconds},
                      {"steps_run", s.steps_run},
                      {"substeps", s.substeps},
                      {"force_evaluations", s.force_evaluations},
                      {"full_evaluations_per_step", per_step},
                      {"time_split", time_split(s)},
                      {"steps_at_end", steps_at_end_json(s)},
                      {"energy_drift", s.energy_drift},
                      {"snapshots", s.snapshots},
                      {"interrupted", interrupted},
                      {"stop_reason", s.stop_reason}});
  return interrupted ? exit_interrupted : 0;
}

}  // namespace

Action add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  o->app = &app;
  auto* sub = app.add_subcommand("run", "Run a simulation from a YAML config (no config: the built-in main job)");
  sub->add_option("config", o->request.config_path, "Parameter file (YAML, SWIFT-style sections)");
  sub->add_option("-P", o->request.overrides, "Override a parameter: Section:key=value (repeatable)");
  sub->add_option("--device", o->request.device, "OpenCL device: index or name substring (default $GCSTREAM_DEVICE, GPU, PoCL)");
  sub->add_option("--out", o->request.out_dir, "Output directory (default Output:directory)");
  sub->add_option("--restart", o->request.restart_dir, "Continue the run in DIR from its latest checkpoint");
  sub->add_option("--json", o->json, "Also write the run summary as JSON to FILE ('-' for stdout)");
  auto* plot = sub->add_flag("--plot", o->plot, "Draw the figures of `gcstream plot` into RUN_DIR/figures at the end "
                                                "(the default for the built-in main job)");
  sub->add_flag("--no-plot", o->no_plot, "No figures at the end")->excludes(plot);
  return [o] { return run_command(*o); };
}

}  // namespace gcstream::cli
