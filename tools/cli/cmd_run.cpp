// gcstream run [CONFIG] [-P Section:key=value ...] [--device D] [--out DIR] [--restart DIR]
// With no config: the built-in quick demo (an in-situ GC on a 60 kpc circular orbit).
#include <cstdio>

#include "cli/commands.h"
#include "cli/analyze_report.h"
#include "cli/json_output.h"
#include "run/run.h"

namespace gcstream::cli {
namespace {

struct RunOptions {
  run::RunRequest request;
  std::string json;
};

int run_command(const RunOptions& o) {
  std::FILE* out = table_stream(o.json);
  run::RunRequest request = o.request;
  request.log = out;
  const auto s = run::run_simulation(request);
  if (s.interrupted)
    std::fprintf(out, "stopped at t = %.4f Gyr after a signal; checkpoint written. Continue with: gcstream run --restart %s\n",
                 s.t_end_gyr, s.directory.c_str());
  else
    std::fprintf(out, "done: %zu particles to t = %.4f Gyr in %ld steps, %.1f s; energy drift %.2e; %zu snapshots, "
                 "diagnostics.csv and used_parameters.yaml in %s\n",
                 s.particles, s.t_end_gyr, s.steps, s.wall_seconds, s.energy_drift, s.snapshots, s.directory.c_str());
  // The run ends with the stream statistics of its last snapshot (gcstream analyze).
  nlohmann::json stats;
  if (!s.interrupted && s.snapshots > 0) {
    char name[32];
    std::snprintf(name, sizeof name, "/snapshot_%03zu.hdf5", s.snapshots - 1);
    AnalyzeOptions a;
    a.input = s.directory + name;
    std::fprintf(out, "stream statistics of %s (gcstream analyze; %s for the whole run):\n", a.input.c_str(),
                 ("gcstream analyze " + s.directory).c_str());
    try {
      stats = run_analysis(a, out).report;
    } catch (const std::exception& e) {
      std::fprintf(out, "  no statistics: %s\n", e.what());
    }
  }
  write_json(o.json, {{"directory", s.directory},
                      {"analysis", stats},
                      {"particles", s.particles},
                      {"t_end_gyr", s.t_end_gyr},
                      {"steps", s.steps},
                      {"wall_seconds", s.wall_seconds},
                      {"energy_drift", s.energy_drift},
                      {"snapshots", s.snapshots},
                      {"interrupted", s.interrupted}});
  return 0;
}

}  // namespace

Action add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  auto* sub = app.add_subcommand("run", "Run a simulation from a YAML config (no config: the built-in quick demo)");
  sub->add_option("config", o->request.config_path, "Parameter file (YAML, SWIFT-style sections)");
  sub->add_option("-P", o->request.overrides, "Override a parameter: Section:key=value (repeatable)");
  sub->add_option("--device", o->request.device, "OpenCL device: index or name substring (default $GCSTREAM_DEVICE, GPU, PoCL)");
  sub->add_option("--out", o->request.out_dir, "Output directory (default Output:directory)");
  sub->add_option("--restart", o->request.restart_dir, "Continue the run in DIR from its latest checkpoint");
  sub->add_option("--json", o->json, "Also write the run summary as JSON to FILE ('-' for stdout)");
  return [o] { return run_command(*o); };
}

}  // namespace gcstream::cli
