#pragma once
#include <string>
#include <vector>

#include "cli/bench_common.h"

namespace gcstream::cli {

// The standard test bodies: a King GC (1e4 x 5 Msun, 2 pc) 0.5 kpc from the centre of
// a Dehnen gamma = 1 subhalo (750 Msun, 20 pc particles) of mass M0 in `sizes`
// (1e8: r0 = 0.75 kpc, 1.43e5 particles; 1e9: r0 = 1.6 kpc, 1.34e6 particles). `gamma`
// 0 gives the cored subhalos of SCo and LCo instead, whose accelerations vanish at the
// centre (what the relative opening criterion is sensitive to).
struct BenchTreeOptions {
  BenchCommon common{"", "", 3, 1};
  std::vector<double> sizes{1e8, 1e9};
  double gamma = 1;  // the subhalo's inner slope
  std::vector<std::string> solvers{"tree", "fmm"};  // run in this order, side by side
  std::vector<double> thetas{0.4, 0.5, 0.6, 0.7, 0.8};  // the tree's (cell side)
  std::vector<double> fmm_thetas{0.7, 0.8, 0.9, 1.0};        // the fmm's (cell extents; 1.0: a run's default)
  std::vector<double> fmm_target_thetas;  // empty: FmmConfig default; else one row per value and theta
  unsigned fmm_order = 0;     // 0: FmmConfig default
  unsigned fmm_source_order = 0;  // 0: FmmConfig default (2: quadrupole sources, 3: octupole)
  std::size_t sample = 2000;  // particles checked against the double direct sum
  unsigned leaf_size = 0;     // 0: TreeConfig default
  double soft_open = -1;      // < 0: TreeConfig default
  unsigned group_vectors = 0; // 0: TreeConfig default
  unsigned vector_width = 0;  // 0: TreeConfig default
  bool bmax_opening = false;
  // Tree only: after each theta's geometric row, one row per alpha with the relative
  // criterion (theta its guard), timed after a first, geometric evaluation.
  std::vector<double> alphas;
};

int run_bench_tree(const BenchTreeOptions& o);

}  // namespace gcstream::cli
