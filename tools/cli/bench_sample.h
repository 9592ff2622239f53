#pragma once
#include "cli/bench_common.h"

namespace gcstream::cli {

// Defaults: the LCo subhalo (1e9 Msun, 1.6 kpc, cored), 750 Msun particles (1.33e6).
struct BenchSampleOptions {
  BenchCommon common{"", "", 1, 0};
  double mass = 1e9, r0 = 1.6, gamma = 0, particle_mass = 750;
};

int run_bench_sample(const BenchSampleOptions& o);

}  // namespace gcstream::cli
