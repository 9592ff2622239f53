#pragma once
// Restart files: a snapshot in the GADGET-4 layout (full double precision, so a
// restart continues bitwise) plus a `Checkpoint` group with the integrator's state.
#include <cstdint>
#include <string>
#include <vector>

#include "io/snapshot.h"

namespace gcstream::io {

struct Checkpoint {
  Snapshot state;  // particles in the run's own order (restored exactly on reading)
  std::int64_t step = 0;
  std::vector<std::uint8_t> levels;  // per-particle block level; empty or one per particle
  double next_snapshot_time = 0, next_diagnostics_time = 0;  // internal time units
  std::uint32_t snapshot_count = 0;
  // The float32 force reference point in effect for the forces at this time, and the
  // run's initial total energy: both needed for a restart to continue exactly.
  double reference[3] = {0, 0, 0};
  // The particle the reference point follows from here on; -1: none stored (choose one).
  std::int64_t reference_anchor = -1;
  double energy0 = 0;
  std::string config_yaml;  // the run's used parameters
  // Set by read_latest_checkpoint when it fell back to checkpoint.prev.h5 (says why).
  std::string note;
};

// Writes dir/checkpoint.h5.tmp completely, then renames an existing checkpoint.h5
// to checkpoint.prev.h5 (the previous one is kept) and the temporary to
// checkpoint.h5. A failure at any point leaves the existing checkpoints as they were.
void write_checkpoint(const std::string& dir, const Checkpoint& cp);

// Reads dir/checkpoint.h5; if it is missing or unreadable, dir/checkpoint.prev.h5,
// saying so in `note`. Throws std::runtime_error (one line) when neither is readable.
Checkpoint read_latest_checkpoint(const std::string& dir);

// Reads one checkpoint file.
Checkpoint read_checkpoint(const std::string& path);

}  // namespace gcstream::io
