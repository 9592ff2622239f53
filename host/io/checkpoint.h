#pragma once
// Restart files: a snapshot in the GADGET-4 layout (full double precision, so a
// restart continues bitwise) plus a `Checkpoint` group that holds each run module's
// state under names the module chooses (SWIFT's per-module dump and restore): scalar
// attributes (real or integer) and per-particle byte or float arrays in the run's own
// order.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "io/snapshot.h"

namespace gcstream::io {

struct Checkpoint {
  Snapshot state;           // particles in the run's own order (restored exactly on reading)
  std::string config_yaml;  // the run's used parameters
  std::map<std::string, double> reals;
  std::map<std::string, std::int64_t> integers;
  std::map<std::string, std::vector<std::uint8_t>> per_particle;  // one entry per particle
  std::map<std::string, std::vector<float>> per_particle_floats;   // one entry per particle
  // Set by read_latest_checkpoint when it fell back to checkpoint.prev.h5 (says why).
  std::string note;
  std::string source;  // the file read, for messages

  // A module's value; a missing one is a one-line std::runtime_error naming the file.
  double real(const std::string& name) const;
  std::int64_t integer(const std::string& name) const;
  const std::vector<std::uint8_t>& bytes(const std::string& name) const;
  const std::vector<float>& floats(const std::string& name) const;
  bool has(const std::string& name) const;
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
