#pragma once
#include <memory>
#include <string>

#include "cl/device_array.h"
#include "cl/runtime.h"
#include "gravity/force_solver.h"
#include "gravity/tree_build.h"
#include "gravity/tree_solver.h"

namespace gcstream {

// Accuracy and tuning of the cell-cell solver.
struct FmmConfig {
  // Cell-cell acceptance: |com_T - com_S| > (b_T + b_S) / theta, b the largest particle
  // distance from a cell's centre of mass (falcON's criterion; its values compare with
  // falcON's theta, not with the tree's cell-side theta). Must lie in (0, 1].
  // The library's 0.45 (median ~6e-5, p99 ~1e-3 on the bench body), which the fmm tests
  // build on, is tighter than a run's Gravity:fmm_theta 1.0 (with target_theta 0.7):
  // bench tree's 1.43e5 body gives median 1.04e-3, p99 6.67e-3 there (README).
  double theta = 0.45;
  // A local expansion also needs b_T / d <= target_theta (M_T / M_S)^(1/5) (fmm_accept in
  // kernels/fmm_walk.cl): its truncation at the targets does not shrink with the source,
  // and weighs in proportion to the source's mass against the target cell's. Leaves
  // (M2P) skip it. The plain limit b_T / d <= 0.5 it replaced lowered bench tree's 99th
  // percentile at theta 0.9 from 8.9e-3 to 5.7e-3 (its worst targets sat in the halo's
  // large outer cells); at theta 1.0 the mass-weighted 0.7 takes 0.64x the plain 0.5's
  // M2P at lower errors.
  double target_theta = 0.7;
  // Cells nearer than soft_open * (h_T + h_S) to a target are not expanded (as the tree).
  double soft_open = 2.0;
  // Evaluations for an active subset of at most refit_max_fraction of the particles refit
  // the last tree built for the same particles; larger ones rebuild. A refit cell holds
  // the particles that were in it at the build, so each sits off its cell's centre by
  // its own drift: the local expansions' error then correlates with the velocities and
  // feeds the energy (tests/tree/test_fmm_refit.cpp; SCu with steps up to 2 Myr, whose
  // odd-Myr subsets hold ~30% of the particles, gained 1.5e-3 of its binding energy in
  // 0.5 Gyr). A GC's fine levels (a few % of the particles) refit as before; 0: every
  // evaluation rebuilds.
  double refit_max_fraction = 0.125;
  // Order of the local Taylor expansions (the sources': source_order); the M2L keeps
  // the terms of total order |n| + |k| <= order (fmm_m2l_lanes). The force error from
  // the targets' side falls as theta^order: falcON's order 3 gives a 99th percentile of
  // 5e-2 at theta 0.5 on the GC-in-subhalo test body, order 5 6.5e-3.
  unsigned order = 5;
  // Source multipoles: 2 (monopole + quadrupole) or 3 (and the octupole, which enters
  // the local expansions to order - 3 and the leaves' M2P in full). Octupoles lower the
  // median error 2.7x at theta 0.6 on the fmm tests' body but not the 99th percentile,
  // which comes from the targets' side (1.5x the cost before the M2L's total-order
  // truncation; not measured since).
  unsigned source_order = 2;
  // Larger leaves trade M2L for particle pairs, which run on float vectors: 32 is 1.4x
  // faster than 16 at theta 0.8 (bench tree).
  unsigned leaf_size = 32;
  unsigned sort_chunks = 0;  // radix sort work items (0: the device's kernel table)
  // Deferred sources an internal cell lists in private memory during its one walk; a
  // cell deferring more walks its sources a second time to write them (same lists).
  unsigned defer_cap = 256;
  // The walk's pending-source lists start at this many entries per node of the widest
  // level (at least 1024); a walk that overflows them runs again with them grown.
  unsigned list_per_node = 32;

  // Validated, with device defaults filled in; throws std::invalid_argument.
  FmmConfig resolved(const cl::DeviceInfo& device) const;
  std::string describe() const;
};

// A dual tree walk with local Taylor expansions (order 5 by default) passed down the tree and
// multipole sources (kernels/fmm_expansion.cl, fmm_walk.cl), on the tree of
// TreeBuilder: M2L in float lanes of source cells, particle pairs in float target vectors,
// expansions and L2L in double, L2P on float target vectors. One launch per tree level; a target's force depends only
// on the nodes above it, so an active subset runs only the nodes holding active
// particles and gets bitwise the forces of a full evaluation.
class FmmSolver final : public ForceSolver {
 public:
  explicit FmmSolver(std::shared_ptr<cl::Runtime> runtime, FmmConfig config = {});

  std::string name() const override { return "fmm"; }
  const FmmConfig& config() const { return config_; }

  // Throws std::invalid_argument for degenerate input (see TreeBuilder::build).
  void compute(const DeviceParticles& particles, const ActiveSet& active, const Vec3& reference, double G,
               cl::DeviceArray<cl_double4>& acc_pot) override;

  // particle_interactions: pairs per target; cell_interactions: M2L per target (leaf
  // and ancestors' expansions counted once per node, divided by the targets) plus M2P,
  // target_expansions the M2P alone.
  TreeStats last_stats();
  const DeviceTree& tree() const { return tree_; }
  // Walks the last evaluation took: 1, or more when its pending-source lists overflowed.
  unsigned last_walk_passes() const { return walk_passes_; }

 private:
  void mark_active(const ActiveSet& active);
  void walk_levels(bool use_active, double G, cl::DeviceArray<cl_double4>& acc_pot);

  std::shared_ptr<cl::Runtime> rt_;
  FmmConfig config_;
  TreeBuilder builder_;
  DeviceTree tree_;
  bool single_item_groups_;
  ::cl::Kernel cells_, mark_nodes_, level_, mark_targets_;
  cl::DeviceArray<cl_double4> cell_, size_;
  cl::DeviceArray<cl_double8> quad_;
  cl::DeviceArray<cl_double16> oct_;
  // What the walk reads for every source it visits, in float (one cache line), and the
  // quadrupoles of the leaves' M2P.
  cl::DeviceArray<cl_float8> rec_, quad_f_;
  cl::DeviceArray<cl_uint> parent_, node_active_, active_flag_, prefix_, flag_total_, items_used_, dummy_;
  cl::DeviceArray<cl_uint> items_[2];
  cl::DeviceArray<cl_double> local_;
  cl::DeviceArray<cl_uint2> node_list_;
  cl::DeviceArray<cl_uint4> stats_;
  std::uint64_t built_for_ = 0;  // DeviceParticles::upload_id of the tree (0: none)
  unsigned walk_passes_ = 0;
};

}  // namespace gcstream
