#include "gravity/tree_build.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "cl/error.h"
#include "cl/kernel_args.h"
#include "cl/kernel_profile.h"

namespace gcstream {
namespace {

constexpr unsigned key_bits = 21;      // per axis, as TREE_KEY_BITS in the kernels
constexpr std::size_t bound_chunks = 64;

std::size_t groups_of(std::size_t n, std::size_t wgs) { return (n + wgs - 1) / wgs * wgs; }

cl_double4 to_cl(const Vec3& v) { return cl_double4{{v.x, v.y, v.z, 0.0}}; }

// Grows `a` to at least `n` entries, keeping the first `keep`.
template <class T>
void grow(cl::Runtime& rt, cl::DeviceArray<T>& a, std::size_t n, std::size_t keep, const char* what) {
  if (a.size() >= n) return;
  cl::DeviceArray<T> bigger(rt, n, what);
  if (keep > 0)
    cl::checked(std::string("copying ") + what, [&] {
      rt.queue().enqueueCopyBuffer(a.buffer(), bigger.buffer(), 0, 0, keep * sizeof(T));
    });
  a = std::move(bigger);
}

// The moments recover masses from the sources' G m.
void require_positive_G(double G) {
  if (!(G > 0) || !std::isfinite(G)) throw std::invalid_argument("tree: G must be positive and finite");
}

}  // namespace

TreeBuilder::TreeBuilder(std::shared_ptr<cl::Runtime> rt, unsigned sort_chunks, bool moments)
    : rt_(std::move(rt)), primitives_(rt_, sort_chunks),
      single_item_groups_(cl::kernel_profile(rt_->info()).single_item_groups),
      moments_wanted_(moments) {
  const auto& program = rt_->program({"common.cl", "tree_keys.cl", "tree_build.cl", "tree_moments.cl"}, "");
  cl::checked("creating the tree build kernels", [&] {
    bounds_ = ::cl::Kernel(program, "tree_bounds_partial");
    keys_ = ::cl::Kernel(program, "tree_keys");
    rank_ = ::cl::Kernel(program, "tree_rank");
    gather_ = ::cl::Kernel(program, "tree_gather");
    split_ = ::cl::Kernel(program, "tree_split");
    link_ = ::cl::Kernel(program, "tree_link");
    moments_ = ::cl::Kernel(program, "tree_moments");
    pack_ = ::cl::Kernel(program, "tree_pack");
  });
  part_lo_ = cl::DeviceArray<cl_double4>(*rt_, bound_chunks, "tree bounding box (partial)");
  part_hi_ = cl::DeviceArray<cl_double4>(*rt_, bound_chunks, "tree bounding box (partial)");
  part_mass_ = cl::DeviceArray<cl_double2>(*rt_, bound_chunks, "tree mass sums (partial)");
  level_total_ = cl::DeviceArray<cl_uint>(*rt_, 1, "tree level size");
}

void TreeBuilder::build(const DeviceParticles& p, const Vec3& reference, double G, unsigned leaf_size, double theta,
                        bool bmax_opening, DeviceTree& tree) {
  if (p.n == 0) throw std::invalid_argument("tree: no particles");
  require_positive_G(G);
  // Walk records pack a node's particle count into 28 bits.
  if (p.n >= (std::size_t(1) << 28)) throw std::invalid_argument("tree: more than 2^28 particles are not supported");
  tree.n = p.n;
  bounding_box(p, tree);
  sort_particles(p, reference, G, tree);
  build_nodes(leaf_size, tree);
  compute_moments(reference, G, theta, bmax_opening, false, tree);
}

void TreeBuilder::refit(const DeviceParticles& p, const Vec3& reference, double G, double theta, bool bmax_opening,
                        DeviceTree& tree) {
  if (tree.n != p.n || tree.n_nodes == 0) throw std::logic_error("tree refit: no tree built for these particles");
  require_positive_G(G);
  gather(p, reference, G, false, tree);
  compute_moments(reference, G, theta, bmax_opening, true, tree);
}

void TreeBuilder::bounding_box(const DeviceParticles& p, DeviceTree& tree) {
  const std::size_t chunks = std::min(bound_chunks, p.n);
  const cl_uint chunk = static_cast<cl_uint>((p.n + chunks - 1) / chunks);
  std::vector<cl_double4> lo(chunks), hi(chunks);
  std::vector<cl_double2> mb(chunks);
  cl::checked("computing the tree bounding box", [&] {
    cl::set_args(bounds_, static_cast<cl_uint>(p.n), chunk, p.pos.buffer(), p.mass.buffer(), part_lo_.buffer(),
                 part_hi_.buffer(), part_mass_.buffer());
    rt_->queue().enqueueNDRangeKernel(bounds_, ::cl::NullRange, ::cl::NDRange(chunks),
                                      single_item_groups_ ? ::cl::NDRange(1) : ::cl::NullRange);
  });
  part_lo_.read(*rt_, lo.data(), chunks);
  part_hi_.read(*rt_, hi.data(), chunks);
  part_mass_.read(*rt_, mb.data(), chunks);
  double l[3], h[3], mass = 0, bad = 0;
  for (int a = 0; a < 3; ++a) l[a] = INFINITY, h[a] = -INFINITY;
  for (std::size_t c = 0; c < chunks; ++c) {
    for (int a = 0; a < 3; ++a) l[a] = std::min(l[a], lo[c].s[a]), h[a] = std::max(h[a], hi[c].s[a]);
    mass += mb[c].s[0];
    bad += mb[c].s[1];
  }
  if (bad > 0)
    throw std::invalid_argument("tree: " + std::to_string(static_cast<long long>(bad)) + " of " +
                                std::to_string(p.n) + " particles have a NaN or infinite position or mass");
  if (!(mass > 0) || !std::isfinite(mass))
    throw std::invalid_argument("tree: the total mass is " + std::to_string(mass) + "; it must be positive");
  double extent = 0;
  for (int a = 0; a < 3; ++a) extent = std::max(extent, h[a] - l[a]);
  const double scale = std::max({std::fabs(l[0]), std::fabs(l[1]), std::fabs(l[2]), std::fabs(h[0]),
                                 std::fabs(h[1]), std::fabs(h[2])});
  if (extent <= 1e-12 * scale || extent == 0) {
    if (p.n > 1)
      throw std::invalid_argument("tree: all " + std::to_string(p.n) +
                                  " particles are at one point; the tree needs a non-zero extent");
    extent = std::max(1.0, scale);  // a lone particle: any box will do
  }
  // A little margin so that the largest coordinate still maps inside the cube.
  tree.box_side = extent * (1 + 1e-6);
  tree.box_lo = Vec3{0.5 * (l[0] + h[0]), 0.5 * (l[1] + h[1]), 0.5 * (l[2] + h[2])} -
                Vec3{0.5 * tree.box_side, 0.5 * tree.box_side, 0.5 * tree.box_side};
}

void TreeBuilder::sort_particles(const DeviceParticles& p, const Vec3& reference, double G, DeviceTree& tree) {
  const std::size_t n = p.n;
  if (tree.keys.size() < n) {
    tree.keys = cl::DeviceArray<cl_ulong>(*rt_, n, "tree keys");
    tree.order = cl::DeviceArray<cl_uint>(*rt_, n, "tree order");
    tree.rank = cl::DeviceArray<cl_uint>(*rt_, n, "tree ranks");
    tree.src = cl::DeviceArray<cl_float4>(*rt_, n, "tree sources");
    tree.src_half_eps = cl::DeviceArray<cl_float>(*rt_, n, "tree source softening");
  }
  const ::cl::NDRange global(groups_of(n, 64));
  cl::checked("computing the tree keys", [&] {
    cl::set_args(keys_, static_cast<cl_uint>(n), p.pos.buffer(), to_cl(tree.box_lo),
                 std::ldexp(1.0, key_bits) / tree.box_side, tree.keys.buffer(), tree.order.buffer());
    // Four particles per item (tree_keys).
    rt_->queue().enqueueNDRangeKernel(keys_, ::cl::NullRange, ::cl::NDRange(groups_of((n + 3) / 4, 64)),
                                      ::cl::NullRange);
  });
  primitives_.sort_pairs(tree.keys, tree.order, n);
  cl::checked("ranking the sorted particles", [&] {
    cl::set_args(rank_, static_cast<cl_uint>(n), tree.order.buffer(), tree.rank.buffer());
    rt_->queue().enqueueNDRangeKernel(rank_, ::cl::NullRange, global, ::cl::NullRange);
  });
  gather(p, reference, G, true, tree);
}

void TreeBuilder::gather(const DeviceParticles& p, const Vec3& reference, double G, bool with_softening,
                         DeviceTree& tree) {
  const std::size_t n = p.n;
  const ::cl::NDRange global(groups_of(n, 64));
  cl::checked("gathering the particles in key order", [&] {
    cl::set_args(gather_, static_cast<cl_uint>(n), tree.rank.buffer(), p.pos.buffer(), p.mass.buffer(),
                 p.softening.buffer(), to_cl(reference), G, cl_int(with_softening ? 1 : 0), tree.src.buffer(),
                 tree.src_half_eps.buffer());
    rt_->queue().enqueueNDRangeKernel(gather_, ::cl::NullRange, global, ::cl::NullRange);
  });
}

void TreeBuilder::reserve_nodes(DeviceTree& tree, std::size_t needed) {
  if (tree.node.size() >= needed) return;
  const std::size_t cap = std::max(needed, tree.node.size() * 3 / 2);
  grow(*rt_, tree.node, cap, tree.n_nodes, "tree nodes");
}

void TreeBuilder::build_nodes(unsigned leaf_size, DeviceTree& tree) {
  tree.level_first.assign(1, 0);
  tree.level_count.assign(1, 1);
  reserve_nodes(tree, std::max<std::size_t>(1024, tree.n / 4));
  const cl_uint4 root{{0, static_cast<cl_uint>(tree.n), 0, 0}};
  tree.node.write(*rt_, &root, 1);
  tree.n_nodes = 1;
  for (cl_uint level = 0;; ++level) {
    const std::size_t first = tree.level_first.back(), count = tree.level_count.back();
    grow(*rt_, n_children_, count, 0, "tree child counts");
    grow(*rt_, child_range_, 8 * count, 0, "tree child ranges");
    const ::cl::NDRange global(groups_of(count, 64));
    cl::checked("splitting tree nodes", [&] {
      cl::set_args(split_, level, static_cast<cl_uint>(first), static_cast<cl_uint>(count),
                   static_cast<cl_uint>(leaf_size), tree.node.buffer(), tree.keys.buffer(), n_children_.buffer(),
                   child_range_.buffer());
      rt_->queue().enqueueNDRangeKernel(split_, ::cl::NullRange, global, ::cl::NullRange);
    });
    primitives_.exclusive_scan(n_children_, count, level_total_);
    cl_uint total = 0;
    level_total_.read(*rt_, &total, 1);
    if (total == 0) break;
    reserve_nodes(tree, tree.n_nodes + total);
    cl::checked("linking tree nodes", [&] {
      cl::set_args(link_, level, static_cast<cl_uint>(first), static_cast<cl_uint>(count),
                   static_cast<cl_uint>(tree.n_nodes), tree.node.buffer(), n_children_.buffer(), child_range_.buffer());
      rt_->queue().enqueueNDRangeKernel(link_, ::cl::NullRange, global, ::cl::NullRange);
    });
    tree.level_first.push_back(tree.n_nodes);
    tree.level_count.push_back(total);
    tree.n_nodes += total;
  }
}

void enqueue_levels_bottom_up(::cl::CommandQueue& queue, ::cl::Kernel& kernel, const DeviceTree& tree) {
  for (std::size_t l = tree.level_first.size(); l-- > 0;) {
    const std::size_t count = tree.level_count[l];
    if (count == 0) continue;
    kernel.setArg(0, static_cast<cl_uint>(tree.level_first[l]));
    kernel.setArg(1, static_cast<cl_uint>(count));
    queue.enqueueNDRangeKernel(kernel, ::cl::NullRange, ::cl::NDRange(groups_of(count, 64)), ::cl::NullRange);
  }
}

void TreeBuilder::compute_moments(const Vec3& reference, double G, double theta, bool bmax_opening, bool refit,
                                  DeviceTree& tree) {
  if (!moments_wanted_) return;
  const std::size_t cap = tree.node.size();
  if (tree.com_m.size() < tree.n_nodes) {
    tree.com_m = cl::DeviceArray<cl_double4>(*rt_, cap, "tree node moments");
    tree.second = cl::DeviceArray<cl_double8>(*rt_, cap, "tree node second moments");
    tree.h_max = cl::DeviceArray<cl_float>(*rt_, cap, "tree node softening");
    tree.b_max = cl::DeviceArray<cl_double>(*rt_, cap, "tree node sizes");
    tree.centre_offset = cl::DeviceArray<cl_double>(*rt_, cap, "tree node centre offsets");
    tree.cell_walk = cl::DeviceArray<cl_uint8>(*rt_, cap, "tree cells (walk records)");
    tree.cell_quad = cl::DeviceArray<cl_float8>(*rt_, cap, "tree cells (quadrupole)");
  }
  cl::checked("computing the tree moments", [&] {
    // Args 0 and 1 (a level's nodes) are set per level.
    cl::set_args(moments_, cl_uint(0), cl_uint(0), tree.node.buffer(), tree.src.buffer(), 1.0 / G,
                 tree.src_half_eps.buffer(), tree.com_m.buffer(), tree.second.buffer(), tree.h_max.buffer(),
                 tree.b_max.buffer());
    enqueue_levels_bottom_up(rt_->queue(), moments_, tree);
    const double inv_theta = theta > 0 ? 1.0 / theta : std::numeric_limits<double>::infinity();
    cl::set_args(pack_, static_cast<cl_uint>(tree.n_nodes), tree.node.buffer(), tree.keys.buffer(), tree.com_m.buffer(),
                 tree.second.buffer(), tree.h_max.buffer(), tree.b_max.buffer(), cl_int(bmax_opening ? 1 : 0),
                 to_cl(tree.box_lo - reference), tree.box_side, inv_theta, G, cl_int(refit ? 1 : 0),
                 tree.centre_offset.buffer(), tree.cell_walk.buffer(), tree.cell_quad.buffer());
    rt_->queue().enqueueNDRangeKernel(pack_, ::cl::NullRange, ::cl::NDRange(groups_of(tree.n_nodes, 64)),
                                      ::cl::NullRange);
  });
}

}  // namespace gcstream
