#pragma once
// `gcstream suite run`: the unfinished runs of a suite on this machine, N at a time,
// each a `gcstream run` process of its own (restarted from its checkpoint where it was
// interrupted); devices assigned round-robin over the N slots. SIGTERM or SIGINT stops
// the children cleanly (each writes a checkpoint and exits 75) and a later call
// continues.
#include <cstdio>
#include <string>
#include <vector>

namespace gcstream::suite {

struct LocalOptions {
  std::string dir;
  int jobs = 1;
  std::vector<std::string> devices;  // empty: each child's default device
  std::FILE* log = stdout;
};

struct LocalResult {
  int started = 0, done = 0, failed = 0, interrupted = 0, skipped_done = 0;
  bool stopped = false;  // by a signal
};

LocalResult run_local(const LocalOptions& o);

}  // namespace gcstream::suite
