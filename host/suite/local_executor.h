#pragma once
// `gcstream suite run`: the unfinished runs of a suite on this machine, N at a time,
// each a `gcstream run` process of its own (restarted from its checkpoint where it was
// interrupted); devices assigned round-robin over the N slots. SIGTERM or SIGINT stops
// the children cleanly (each writes a checkpoint and exits 75) and a later call
// continues. The suite directory is locked for the executor's life (a second executor is
// refused); each run is checked again under its own lock just before its start, and the
// child inherits that lock (io/directory_lock.h). `runs` picks some runs and their order
// (the urgent ones of a long grid first); the others are left as they are.
#include <cstdio>
#include <string>
#include <vector>

namespace gcstream::suite {

struct LocalOptions {
  std::string dir;
  int jobs = 1;
  std::vector<std::string> devices;  // empty: each child's default device
  std::vector<std::string> runs;     // empty: every run in the manifest's order; else these, in this order
  std::FILE* log = stdout;
};

struct LocalResult {
  int started = 0, done = 0, failed = 0, interrupted = 0, skipped_done = 0;
  int skipped_held = 0;  // running elsewhere, held by Slurm, stale, or taken since the queue was made
  int refused = 0;       // a child found the run taken (exit kExitLocked)
  bool stopped = false;  // by a signal
};

LocalResult run_local(const LocalOptions& o);

}  // namespace gcstream::suite
