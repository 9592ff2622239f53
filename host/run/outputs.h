#pragma once
// The observe phase's schedule and files: snapshots every Output:snapshot_interval
// (and at t_end), diagnostics rows every Output:diagnostics_interval, both counted in
// steps of Integration:dt_max so that they fall on synchronised states.
#include <cstddef>
#include <memory>

#include "config/run_config.h"
#include "io/checkpoint.h"
#include "io/run_directory.h"
#include "run/diagnostics.h"

namespace gcstream::run {

struct OutputSettings {
  long snapshot_every = 1, diagnostics_every = 1;  // in steps
  // Output:snapshot_interval (Gyr), Output:diagnostics_interval (Myr), Integration:dt_max (Myr).
  static OutputSettings from_config(const config::RunConfig& cfg);
};

class RunOutputs {
 public:
  RunOutputs(const io::RunDirectory& dir, const OutputSettings& settings) : dir_(dir), settings_(settings) {}

  bool snapshot_due(long step, long total_steps) const {
    return step % settings_.snapshot_every == 0 || step == total_steps;
  }
  bool diagnostics_due(long step) const { return step % settings_.diagnostics_every == 0; }
  // The first step after `step` at which a snapshot or a diagnostics row is due (at most
  // total_steps): the integrator synchronises there.
  long next_due(long step, long total_steps) const;

  // Opens diagnostics.csv: a new file with its header, or (restart) appended to after
  // its rows later than keep_until_gyr (the checkpoint's time) are cut.
  void open_diagnostics(bool append, double keep_until_gyr);
  void write_diagnostics(const DiagnosticsRow& row) { csv_->write(row); }
  // The next snapshot_NNN.hdf5.
  void write_snapshot(const io::Snapshot& state);
  std::size_t snapshots() const { return snapshots_; }

  // Checkpoint state: SnapshotCount, the number of the next snapshot.
  void dump(io::Checkpoint& cp) const;
  void restore(const io::Checkpoint& cp);

 private:
  io::RunDirectory dir_;
  OutputSettings settings_;
  std::unique_ptr<DiagnosticsCsv> csv_;
  std::size_t snapshots_ = 0;
};

}  // namespace gcstream::run
