#pragma once
// A run directory and the names of its files, in one place: the driver writes them,
// `analyze`, `plot` and the suites read them.
//   snapshot_000.hdf5 ...   snapshots (GADGET-4 layout), numbered from 0
//   diagnostics.csv         one row per diagnostics time
//   checkpoint.h5           the latest checkpoint; checkpoint.prev.h5 the one before
//   used_parameters.yaml    every parameter value the run used
//   status.json             what state the run is in (see run/run_status.h)
//   stop                    created by a user or a batch script: stop cleanly
//   figures/                `gcstream plot`'s output
// Every file is written through io::write_file_atomically.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace gcstream::io {

class RunDirectory {
 public:
  explicit RunDirectory(std::string path) : path_(std::move(path)) {}

  const std::string& path() const { return path_; }
  std::string snapshot(std::size_t k) const;  // snapshot_%03zu.hdf5
  std::string diagnostics() const;
  std::string checkpoint() const;
  std::string previous_checkpoint() const;
  std::string used_parameters() const;
  std::string status() const;
  std::string stop_file() const;
  std::string figures() const;

  // The snapshots present, in time order; throws std::runtime_error (one line) when
  // `path` is not a directory or holds none.
  std::vector<std::string> snapshots() const;
  bool exists() const;
  bool has_checkpoint() const;
  // Any file but the lock's own (io/directory_lock.h).
  bool holds_run_files() const;

  // Makes the directory ready for a new run: created if missing; an existing directory
  // holding more than the lock's files is refused (one line naming it and what to do) unless overwrite is true.
  void prepare_new(bool overwrite) const;

  // Writes one of the directory's text files (a path from above) atomically.
  void write_text(const std::string& file, const std::string& text) const;

  // True once when the stop file exists: it is removed (so that the restart does not
  // stop at once) and the request returned. Cheap (one stat) when there is none.
  bool take_stop_request() const;

 private:
  std::string file(const char* name) const;
  std::string path_;
};

// N of "snapshot_N.hdf5" (any number of digits); nothing for other names.
std::optional<unsigned long long> snapshot_number(const std::string& file_name);

}  // namespace gcstream::io
