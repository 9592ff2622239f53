// gcstream analyze: the stream statistics of docs/physics.md#observables for one snapshot, or
// for every snapshot of a run directory with their time series.
#include "cli/analyze_report.h"
#include "cli/commands.h"
#include "cli/json_output.h"

namespace gcstream::cli {
namespace {

struct AnalyzeCommand {
  AnalyzeOptions analysis;
  std::string json;
  std::string export_path;
};

int run_analyze(const AnalyzeCommand& c) {
  const auto out = run_analysis(c.analysis, table_stream(c.json));
  if (!c.json.empty()) write_json(c.json, out.report);
  if (!c.export_path.empty()) write_json(c.export_path, out.points);
  return 0;
}

}  // namespace

Action add_analyze_command(CLI::App& app) {
  auto c = std::make_shared<AnalyzeCommand>();
  auto* sub = app.add_subcommand(
      "analyze", "Stream statistics (w, sigma_Lz, sigma_vlos per segment, profiles, counts) of a snapshot or run directory");
  sub->add_option("input", c->analysis.input, "SNAPSHOT (.hdf5) or RUN_DIR (all its snapshot_NNN.hdf5 and a time series)")
      ->required();
  add_analyze_options(sub, c->analysis);
  sub->add_option("--json", c->json,
                  "Write the statistics as JSON to FILE ('-' for stdout): per snapshot w_pc, w_pc_err, sigma_lz, "
                  "sigma_lz_err, sigma_vlos, sigma_vlos_err, definition (plain or clipped), w_narrow_pc, w_cocoon_pc, "
                  "f_cocoon, all segmentations, profiles; time_series for a run dir");
  sub->add_option("--export", c->export_path,
                  "Write the last snapshot's phi1, phi2, L_z of the stars (and a DM subsample) as JSON for plot_stream.py, "
                  "with each star's ICRS RA, Dec, distance, proper motions and v_los");
  return [c] { return run_analyze(*c); };
}

}  // namespace gcstream::cli
