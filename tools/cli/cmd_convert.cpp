// gcstream convert SNAPSHOT --to nemo|csv|gadget [--out FILE]: a snapshot (this code's,
// or another code's GADGET/SWIFT HDF5 file) as NEMO's ASCII format for `atos`, as a
// CSV table, or rewritten in this code's GADGET-4 layout.
#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "cli/json_output.h"
#include "io/snapshot.h"
#include "io/snapshot_text.h"
#include "units.h"

namespace gcstream::cli {
namespace {

struct ConvertOptions {
  std::string input, to, out, json;
  bool force = false;
  io::SnapshotUnits units = io::SnapshotUnits::from_file;
};

std::string default_output(const std::string& input, const std::string& to) {
  std::filesystem::path p(input);
  const std::string stem = (p.parent_path() / p.stem()).string();
  if (to == "csv") return stem + ".csv";
  if (to == "nemo") return stem + ".atos";
  return stem + ".gadget4.hdf5";
}

int run_convert(const ConvertOptions& o) {
  const std::string out = o.out.empty() ? default_output(o.input, o.to) : o.out;
  std::error_code ec;
  if (std::filesystem::equivalent(o.input, out, ec))
    throw std::runtime_error("--out '" + out + "' is the input snapshot");
  if (!o.force && std::filesystem::exists(out)) throw std::runtime_error("'" + out + "' exists; pass --force to replace it");
  const io::Snapshot s = io::read_snapshot(o.input, o.units);
  if (o.to == "csv")
    io::write_snapshot_csv(out, s);
  else if (o.to == "nemo")
    io::write_snapshot_nemo_ascii(out, s);
  else
    io::write_snapshot(out, s);

  std::FILE* table = table_stream(o.json);
  for (const auto& note : s.notes) std::fprintf(table, "note: %s\n", note.c_str());
  std::fprintf(table, "wrote %zu particles at t = %.6g Gyr to %s (%s)\n", s.particles.size(),
               s.time * units::time_unit_gyr, out.c_str(), o.to.c_str());
  if (o.to == "nemo")
    std::fprintf(table, "NEMO: atos in=%s out=SNAP options=mass,pos,vel  (G = 1: kpc, km/s, 232509 Msun)\n", out.c_str());
  write_json(o.json, {{"input", o.input},
                      {"output", out},
                      {"format", o.to},
                      {"particles", s.particles.size()},
                      {"time_gyr", s.time * units::time_unit_gyr},
                      {"notes", s.notes}});
  return 0;
}

}  // namespace

Action add_convert_command(CLI::App& app) {
  auto o = std::make_shared<ConvertOptions>();
  auto* sub = app.add_subcommand("convert", "Convert a snapshot to NEMO's ASCII format, CSV or this code's GADGET-4 layout");
  sub->add_option("snapshot", o->input, "Snapshot file (GADGET/SWIFT HDF5 layout)")->required();
  sub->add_option("--to", o->to, "Output format: nemo (for NEMO's atos), csv, gadget")
      ->required()
      ->check(CLI::IsMember({"nemo", "csv", "gadget"}));
  sub->add_option("--out", o->out, "File to write (default: the snapshot's name with .atos, .csv or .gadget4.hdf5)");
  sub->add_flag("--force", o->force, "Replace an existing file");
  add_units_option(sub, o->units);
  sub->add_option("--json", o->json, "Also write a summary as JSON to FILE ('-' for stdout)");
  return [o] { return run_convert(*o); };
}

}  // namespace gcstream::cli
