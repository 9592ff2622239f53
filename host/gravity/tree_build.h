#pragma once
#include <cstddef>
#include <memory>
#include <vector>

#include "cl/device_array.h"
#include "cl/runtime.h"
#include "particles/device_particles.h"
#include "gravity/tree_primitives.h"
#include "util/vec3.h"

namespace gcstream {

// An octree over the particles, resident on the device (see kernels/tree_*.cl).
struct DeviceTree {
  std::size_t n = 0;        // particles
  std::size_t n_nodes = 0;  // nodes, breadth first; node 0 is the root
  std::vector<std::size_t> level_first, level_count;  // the nodes of each level
  Vec3 box_lo;              // the root cube (absolute coordinates) and its side
  double box_side = 0;

  // Particles in key order: float32 (x, y, z relative to the reference, G m) and half
  // softening; order[s] is the original index of sorted particle s and rank its inverse.
  cl::DeviceArray<cl_ulong> keys;
  cl::DeviceArray<cl_uint> order, rank;
  cl::DeviceArray<cl_float4> src;
  cl::DeviceArray<cl_float> src_half_eps;

  // Nodes: (first particle, count, first child, level | nchild << 8), and for the tree
  // solver (TreeBuilder with moments) their double moments and the float32 records of
  // the walk.
  cl::DeviceArray<cl_uint4> node;
  cl::DeviceArray<cl_double4> com_m;
  cl::DeviceArray<cl_double8> second;
  cl::DeviceArray<cl_float> h_max;
  cl::DeviceArray<cl_double> b_max;
  // |com - geometric centre| of each cell when it was built; a refit keeps it, because
  // the particles, and their centre of mass, move away from the cells the keys made.
  cl::DeviceArray<cl_double> centre_offset;
  // (com, G M, opening radius, max h as float bits | start, count << 4 | nchild)
  cl::DeviceArray<cl_uint8> cell_walk;
  cl::DeviceArray<cl_float8> cell_quad;  // (G S, <h>, <h^2>)
};

// Enqueues kernel once per tree level, the deepest first, so that children are done
// before their parents: args 0 and 1 are the level's first node and its node count.
void enqueue_levels_bottom_up(::cl::CommandQueue& queue, ::cl::Kernel& kernel, const DeviceTree& tree);

// Builds the tree from scratch: bounding box (input validation), Morton keys, radix
// sort, nodes level by level, moments bottom-up and walk records (when asked for). Everything runs on the
// device; the host reads a few numbers per level (the bounding box, node counts).
class TreeBuilder {
 public:
  // moments: the tree solver's moments and walk records (com_m .. cell_quad); without,
  // only the sorted sources and the nodes (the fmm computes its own: fmm_cells).
  TreeBuilder(std::shared_ptr<cl::Runtime> rt, unsigned sort_chunks, bool moments = true);

  // Throws std::invalid_argument for NaN/infinite positions or masses, a total mass
  // that is not positive, more than one particle all at a single point, or G <= 0.
  void build(const DeviceParticles& particles, const Vec3& reference, double G, unsigned leaf_size, double theta,
             bool bmax_opening, DeviceTree& tree);

  // Reuses the tree's particle order and nodes (built by build() for these particles)
  // and recomputes only the moments and walk records from the current positions and
  // masses (softenings stay the build's: a particle's softening is fixed): for
  // the small active sets between rebuilds, whose particles have moved little. Exact
  // moments plus the b_max bound in the opening radius keep the accuracy whatever the
  // drift; only the walk's efficiency decays as cells overlap.
  void refit(const DeviceParticles& particles, const Vec3& reference, double G, double theta, bool bmax_opening,
             DeviceTree& tree);

  TreePrimitives& primitives() { return primitives_; }

 private:
  void bounding_box(const DeviceParticles& p, DeviceTree& tree);
  void sort_particles(const DeviceParticles& p, const Vec3& reference, double G, DeviceTree& tree);
  void gather(const DeviceParticles& p, const Vec3& reference, double G, bool with_softening, DeviceTree& tree);
  void build_nodes(unsigned leaf_size, DeviceTree& tree);
  void compute_moments(const Vec3& reference, double G, double theta, bool bmax_opening, bool refit,
                       DeviceTree& tree);
  void reserve_nodes(DeviceTree& tree, std::size_t needed);

  std::shared_ptr<cl::Runtime> rt_;
  TreePrimitives primitives_;
  bool single_item_groups_;  // chunked kernels: one item per group (CPU tasks), from the kernel table
  bool moments_wanted_;  // (see the constructor)
  ::cl::Kernel bounds_, keys_, rank_, gather_, split_, link_, moments_, pack_;
  cl::DeviceArray<cl_double4> part_lo_, part_hi_;
  cl::DeviceArray<cl_double2> part_mass_;
  cl::DeviceArray<cl_uint> n_children_, level_total_;
  cl::DeviceArray<cl_uint2> child_range_;
};

}  // namespace gcstream
