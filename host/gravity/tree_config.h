#pragma once
#include <string>

#include "cl/device.h"

namespace gcstream {

// Accuracy and tuning of the tree code. The default theta gives a median relative
// acceleration error of ~5e-4 and a 99th percentile of ~3e-3 on the standard
// GC-in-subhalo body (gcstream bench tree; tests/tree check <= 1e-3 and <= 1e-2).
// These are the library's defaults, which the tree tests build on; a run's come from
// its config (Gravity:opening relative, theta 1.0, alpha 0.02 by default: the
// convergence study in the README).
struct TreeConfig {
  // Barnes-Hut tolerance: a cell of side l whose centre of mass is offset by delta from
  // its geometric centre is accepted when the target group's bounding box is farther
  // than l/theta + delta from the centre of mass. 0 opens every cell (direct summation
  // through the tree).
  // theta divides the cell side (Barnes-Hut), not falcON's or Gasoline's particle
  // extent, and the distance runs from the target group's box: values do not compare
  // across codes, errors do (gcstream bench tree).
  double theta = 0.9;
  // Opening radius 2 b_max / (sqrt(3) theta) instead (Gasoline/PKDGRAV; b_max the
  // largest particle distance from the centre of mass): ~20% faster at equal theta on
  // the GC-in-subhalo body, but a thin disk's 99th-percentile error grows 15x.
  bool bmax_opening = false;
  // "geometric" (theta alone) or "relative" (GADGET's criterion on top of it): a cell
  // that passes the geometric test is accepted only if G M l^2 / d^4 <= alpha |a_old|,
  // l ~ theta x the opening radius (the cell's size), d the distance from the target
  // group's box and |a_old| the group's smallest self-gravity acceleration at its last
  // evaluation. The first evaluation (no |a_old|) is geometric; theta is the guard.
  std::string opening = "geometric";
  double alpha = 0.005;  // relative only: GADGET's ErrTolForceAcc
  // Evaluations for an active subset refit the last tree built for the same particles
  // (moments from the current positions, order and nodes kept) instead of rebuilding it.
  bool refit_subsets = true;
  unsigned leaf_size = 16;  // a node with more particles is split (unless at the deepest level)
  // Cells of more than one softening nearer than soft_open * (h_group + h_cell), h = eps/2
  // the largest half-softening of the targets and of the cell, are opened and summed with
  // the exact pair softening (a cell of one softening has an exact mean e^2).
  double soft_open = 2.0;
  // Launch shapes; 0 / "auto": the device's entry in the kernel table (cl/kernel_profile.h).
  unsigned vector_width = 0;  // SIMD lanes (4, 8, 16): the CPU's native float width, 8 on GPUs
  unsigned group_vectors = 0; // a walk serves group_vectors x vector_width targets (1..8)
  unsigned walk_group = 0;    // walk work items per work group (fitted to the kernel's limit)
  std::string rsqrt = "auto"; // as DirectKernelConfig::rsqrt
  unsigned sort_chunks = 0;   // radix sort work items: 16 on CPUs, 1024 on GPUs

  // Validated, with device defaults filled in; throws std::invalid_argument.
  TreeConfig resolved(const cl::DeviceInfo& device) const;
  std::string describe() const;
};

}  // namespace gcstream
