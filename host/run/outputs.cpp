#include "run/outputs.h"

#include <algorithm>
#include <cmath>

#include "units.h"

namespace gcstream::run {

OutputSettings OutputSettings::from_config(const config::RunConfig& cfg) {
  const double dt = cfg.real("Integration", "dt_max") / units::time_unit_myr;  // internal units
  OutputSettings s;
  s.snapshot_every = std::max(1L, std::lround(cfg.real("Output", "snapshot_interval") / units::time_unit_gyr / dt));
  s.diagnostics_every = std::max(1L, std::lround(cfg.real("Output", "diagnostics_interval") / units::time_unit_myr / dt));
  return s;
}

long RunOutputs::next_due(long step, long total_steps) const {
  auto next_multiple = [step](long every) { return (step / every + 1) * every; };
  return std::min({next_multiple(settings_.snapshot_every), next_multiple(settings_.diagnostics_every), total_steps});
}

void RunOutputs::open_diagnostics(bool append, double keep_until_gyr) {
  if (append) cut_diagnostics_after(dir_.diagnostics(), keep_until_gyr);
  csv_ = std::make_unique<DiagnosticsCsv>(dir_.diagnostics(), append);
}

void RunOutputs::write_snapshot(const io::Snapshot& state) { io::write_snapshot(dir_.snapshot(snapshots_++), state); }

void RunOutputs::dump(io::Checkpoint& cp) const { cp.integers["SnapshotCount"] = static_cast<std::int64_t>(snapshots_); }

void RunOutputs::restore(const io::Checkpoint& cp) { snapshots_ = static_cast<std::size_t>(cp.integer("SnapshotCount")); }

}  // namespace gcstream::run
