// gcstream ic CONFIG [-P ...] [--out FILE]: the initial conditions of a run as a
// GADGET-layout HDF5 snapshot (also usable as InitialConditions:file, or by other codes).
#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "cli/json_output.h"
#include "config/run_config.h"
#include "run/scenario.h"

namespace gcstream::cli {
namespace {

struct IcOptions {
  std::string config, out = "ic.hdf5", json;
  std::vector<std::string> overrides;
  bool force = false;
};

int run_ic(const IcOptions& o) {
  const auto cfg = o.config.empty() ? config::RunConfig::quick_demo() : config::RunConfig::load(o.config, o.overrides);
  if (!o.force && std::filesystem::exists(o.out))
    throw std::runtime_error("'" + o.out + "' exists; pass --force to replace it");
  const auto sc = run::build_scenario(cfg);
  io::write_snapshot(o.out, sc.initial);
  std::FILE* out = table_stream(o.json);
  for (const auto& line : sc.log) std::fprintf(out, "%s\n", line.c_str());
  std::fprintf(out, "wrote %zu particles to %s\n", sc.initial.particles.size(), o.out.c_str());
  write_json(o.json, {{"file", o.out}, {"particles", sc.initial.particles.size()}, {"log", sc.log}});
  return 0;
}

}  // namespace

Action add_ic_command(CLI::App& app) {
  auto o = std::make_shared<IcOptions>();
  auto* sub = app.add_subcommand("ic", "Write a run's initial conditions as a GADGET-layout HDF5 snapshot");
  sub->add_option("config", o->config, "Parameter file (default: the quick demo)");
  sub->add_option("-P", o->overrides, "Override a parameter: Section:key=value (repeatable)");
  sub->add_option("--out", o->out, "Snapshot file to write (default ic.hdf5)");
  sub->add_flag("--force", o->force, "Replace an existing file");
  sub->add_option("--json", o->json, "Also write a summary as JSON to FILE ('-' for stdout)");
  return [o] { return run_ic(*o); };
}

}  // namespace gcstream::cli
