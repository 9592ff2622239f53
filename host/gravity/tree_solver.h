#pragma once
#include <memory>
#include <string>

#include "cl/runtime.h"
#include "gravity/force_solver.h"
#include "gravity/tree_build.h"
#include "gravity/tree_config.h"

namespace gcstream {

// What the last tree evaluation did (read from the device on request).
struct TreeStats {
  std::size_t targets = 0, nodes = 0, levels = 0;
  double particle_interactions = 0;  // per target
  double cell_interactions = 0;      // per target
  // Of cell_interactions, cells evaluated at single targets (the fmm's M2P at its
  // leaves); the tree reports 0.
  double target_expansions = 0;
  double interactions() const { return particle_interactions + cell_interactions; }
  // The tree's size and the walk's interaction totals over `targets` targets as
  // per-target averages (what both tree solvers report).
  static TreeStats from_totals(const DeviceTree& tree, double particle_total, double cell_total, double targets);
};

// Barnes-Hut octree with monopole + quadrupole cells, rebuilt on the device at every
// full evaluation (~10 ms for 1.4e5 particles on the CPU) and refitted for active
// subsets (block-step substeps, where a rebuild would cost as much as the walk; the
// error bound does not depend on how far particles moved since a build), and a group walk:
// chunks of group_vectors x vector_width particles adjacent in key order share one
// traversal (kernels/tree_walk.cl). An active list walks only the chunks holding its
// particles, so its forces are bitwise those of a full evaluation with the same
// opening state. Under the relative criterion that state is each particle's |a| from
// its last evaluation, kept on the device between calls: one solver serves one
// particle set, and a checkpoint holds the state its last full evaluation used.
class TreeSolver final : public ForceSolver {
 public:
  explicit TreeSolver(std::shared_ptr<cl::Runtime> runtime, TreeConfig config = {});

  std::string name() const override { return "tree"; }
  const TreeConfig& config() const { return config_; }

  // Throws std::invalid_argument for degenerate input (see TreeBuilder::build).
  void compute(const DeviceParticles& particles, const ActiveSet& active, const Vec3& reference, double G,
               cl::DeviceArray<cl_double4>& acc_pot) override;

  TreeStats last_stats();
  void dump(io::Checkpoint& cp) const override;
  void restore(const io::Checkpoint& cp) override;
  const DeviceTree& tree() const { return tree_; }

 private:
  void build_walk_kernels();
  std::size_t group_size() const;
  // Flags the active particles and lists the groups that hold them; returns their number.
  std::size_t select_groups(const ActiveSet& active);
  void walk(std::size_t items, bool use_list, cl::DeviceArray<cl_double4>& acc_pot);
  bool relative() const { return config_.opening == "relative"; }
  // Sizes the opening state for n particles; a new size starts it afresh (no |a_old|).
  void size_open_acc(std::size_t n);
  void store_open_acc(const ActiveSet& active, const cl::DeviceArray<cl_double4>& acc_pot);

  std::shared_ptr<cl::Runtime> rt_;
  TreeConfig config_;
  TreeBuilder builder_;
  DeviceTree tree_;
  ::cl::Kernel mark_, compact_, walk_, store_open_acc_;
  // The relative criterion's |a_old| by particle index (0: none yet), and the values the
  // last full evaluation read (what a checkpoint taken after it must hold).
  cl::DeviceArray<cl_float> open_acc_, open_acc_at_full_, no_open_acc_;
  cl::DeviceArray<cl_uint> active_flag_, group_flag_, group_list_, group_total_;
  cl::DeviceArray<cl_uint4> stats_;
  std::size_t last_items_ = 0;
  // The particle set the tree was last built for: a subset evaluation refits it. Another
  // set at the same address only costs walk efficiency, never accuracy.
  std::uint64_t built_for_ = 0;  // DeviceParticles::upload_id of the tree (0: none)
};

}  // namespace gcstream
