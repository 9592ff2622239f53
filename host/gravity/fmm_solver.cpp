#include "gravity/fmm_solver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "cl/error.h"
#include "cl/kernel_args.h"
#include "cl/kernel_profile.h"

namespace gcstream {
namespace {

// FMM_NL: the Taylor coefficients up to the expansion order.
std::size_t local_coefficients(unsigned order) { return (order + 1) * (order + 2) * (order + 3) / 6; }

std::size_t round_to(std::size_t n, std::size_t m) { return (n + m - 1) / m * m; }

}  // namespace

FmmConfig FmmConfig::resolved(const cl::DeviceInfo& device) const {
  FmmConfig c = *this;
  if (!(c.theta > 0.0 && c.theta <= 1.0))
    throw std::invalid_argument("fmm theta must lie in (0, 1], not " + std::to_string(c.theta));
  if (c.leaf_size < 1 || c.leaf_size > 256)
    throw std::invalid_argument("fmm leaf size must lie in [1, 256], not " + std::to_string(c.leaf_size));
  if (!(c.target_theta > 0.0 && c.target_theta <= 1.0))
    throw std::invalid_argument("fmm target theta must lie in (0, 1], not " + std::to_string(c.target_theta));
  if (!(c.soft_open >= 0.0 && std::isfinite(c.soft_open)))
    throw std::invalid_argument("fmm soft_open must be finite and >= 0");
  if (c.order < 2 || c.order > 6)
    throw std::invalid_argument("fmm order must lie in [2, 6], not " + std::to_string(c.order));
  if (c.source_order != 2 && c.source_order != 3)
    throw std::invalid_argument("fmm source order must be 2 or 3, not " + std::to_string(c.source_order));
  if (c.defer_cap < 1 || c.defer_cap > 4096)
    throw std::invalid_argument("fmm defer cap must lie in [1, 4096], not " + std::to_string(c.defer_cap));
  if (!(c.refit_max_fraction >= 0.0 && c.refit_max_fraction <= 1.0))
    throw std::invalid_argument("fmm refit_max_fraction must lie in [0, 1], not " + std::to_string(c.refit_max_fraction));
  if (c.list_per_node < 1)
    throw std::invalid_argument("fmm list_per_node must be at least 1");
  if (c.sort_chunks == 0) c.sort_chunks = cl::kernel_profile(device).sort_chunks;
  return c;
}

std::string FmmConfig::describe() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "fmm(theta=%.3g, target_theta=%.3g, order=%u, sources=%s, leaf=%u, soft_open=%.3g)",
                theta, target_theta, order,
                source_order == 3 ? "octupole" : "quadrupole", leaf_size, soft_open);
  return buf;
}

FmmSolver::FmmSolver(std::shared_ptr<cl::Runtime> runtime, FmmConfig config)
    : rt_(std::move(runtime)),
      config_(config.resolved(rt_->info())),
      builder_(rt_, config_.sort_chunks, false),  // the fmm's own moments and records (fmm_cells)
      single_item_groups_(cl::kernel_profile(rt_->info()).single_item_groups) {
  if (!rt_->info().fp64)
    throw std::runtime_error("device " + rt_->info().name + " lacks cl_khr_fp64, which gcstream needs for particle state");
  // M2L over fmm_lanes source cells, particle pairs over the tree walk's float vectors.
  const cl::KernelProfile profile = cl::kernel_profile(rt_->info());
  const bool request_x86 = profile.rsqrt == "auto" || profile.rsqrt == "x86";
  const std::string options = cl::rsqrt_options(profile.rsqrt, request_x86) +
                              " -DVW=" + std::to_string(profile.tree_vector_width) +
                              " -DFMM_CHUNK=" + std::to_string(config_.leaf_size) +
                              " -DFMM_ORDER=" + std::to_string(config_.order) +
                              " -DFMM_SOURCE_ORDER=" + std::to_string(config_.source_order) +
                              " -DFMM_LANES=" + std::to_string(profile.fmm_lanes) +
                              " -DFMM_DEFER_CAP=" + std::to_string(config_.defer_cap);
  const auto& program = rt_->program(
      {"common.cl", "vector_math.cl", "tree_targets.cl", "fmm_expansion.cl", "fmm_walk.cl"}, options);
  cl::checked("creating the fmm kernels", [&] {
    cells_ = ::cl::Kernel(program, "fmm_cells");
    mark_nodes_ = ::cl::Kernel(program, "fmm_mark_nodes");
    level_ = ::cl::Kernel(program, "fmm_level");
    mark_targets_ = ::cl::Kernel(program, "tree_mark_targets");
  });
  flag_total_ = cl::DeviceArray<cl_uint>(*rt_, 1, "fmm active count");
  items_used_ = cl::DeviceArray<cl_uint>(*rt_, 1, "fmm pending list fill");
  dummy_ = cl::DeviceArray<cl_uint>(*rt_, 1, "fmm unused");
}

void FmmSolver::compute(const DeviceParticles& p, const ActiveSet& active, const Vec3& reference, double G,
                        cl::DeviceArray<cl_double4>& acc_pot) {
  if (p.n == 0 || active.count == 0) return;
  if (acc_pot.size() < p.n) throw std::logic_error("FmmSolver: acceleration buffer smaller than the particle set");
  // The tree's walk records (theta, b_max opening) are not built for the fmm.
  const bool small_subset = !active.all && static_cast<double>(active.count) <= config_.refit_max_fraction * p.n;
  if (small_subset && built_for_ != 0 && built_for_ == p.upload_id && tree_.n == p.n) {
    builder_.refit(p, reference, G, 1.0, false, tree_);
  } else {
    built_for_ = 0;  // a failed build leaves no tree to refit
    builder_.build(p, reference, G, config_.leaf_size, 1.0, false, tree_);
    built_for_ = p.upload_id;
  }
  const std::size_t cap = tree_.node.size();
  if (cell_.size() < tree_.n_nodes) {
    cell_ = cl::DeviceArray<cl_double4>(*rt_, cap, "fmm cells");
    size_ = cl::DeviceArray<cl_double4>(*rt_, cap, "fmm cell sizes");
    quad_ = cl::DeviceArray<cl_double8>(*rt_, cap, "fmm cell quadrupoles");
    oct_ = cl::DeviceArray<cl_double16>(*rt_, cap, "fmm cell octupoles");
    rec_ = cl::DeviceArray<cl_float8>(*rt_, cap, "fmm walk records");
    quad_f_ = cl::DeviceArray<cl_float8>(*rt_, cap, "fmm float quadrupoles");
    parent_ = cl::DeviceArray<cl_uint>(*rt_, cap, "fmm parents");
    node_active_ = cl::DeviceArray<cl_uint>(*rt_, cap, "fmm active nodes");
    local_ = cl::DeviceArray<cl_double>(*rt_, cap * 2 * local_coefficients(config_.order), "fmm local expansions");  // two softening slots
    node_list_ = cl::DeviceArray<cl_uint2>(*rt_, cap, "fmm pending lists");
    stats_ = cl::DeviceArray<cl_uint4>(*rt_, cap, "fmm statistics");
  }
  if (active.all) {
    cl::checked("flagging the fmm nodes", [&] {
      rt_->queue().enqueueFillBuffer(node_active_.buffer(), cl_uint(1), 0, tree_.n_nodes * sizeof(cl_uint));
    });
  } else {
    mark_active(active);
  }
  walk_levels(!active.all, G, acc_pot);
}

void FmmSolver::mark_active(const ActiveSet& active) {
  const std::size_t n = tree_.n, nodes = tree_.n_nodes;
  if (active_flag_.size() < n) active_flag_ = cl::DeviceArray<cl_uint>(*rt_, n, "fmm active flags");
  cl::DeviceArray<cl_uint>& prefix = prefix_;  // exclusive scan of the flags: O(1) node tests
  if (prefix.size() < n) prefix = cl::DeviceArray<cl_uint>(*rt_, n, "fmm active prefix");
  cl::checked("flagging the fmm targets", [&] {
    auto& q = rt_->queue();
    q.enqueueFillBuffer(active_flag_.buffer(), cl_uint(0), 0, n * sizeof(cl_uint));
    mark_targets_.setArg(0, static_cast<cl_uint>(active.count));
    mark_targets_.setArg(1, active.index.buffer());
    mark_targets_.setArg(2, tree_.rank.buffer());
    mark_targets_.setArg(3, cl_uint(1));
    mark_targets_.setArg(4, active_flag_.buffer());
    mark_targets_.setArg(5, active_flag_.buffer());
    q.enqueueNDRangeKernel(mark_targets_, ::cl::NullRange, ::cl::NDRange(round_to(active.count, 64)), ::cl::NullRange);
    q.enqueueCopyBuffer(active_flag_.buffer(), prefix.buffer(), 0, 0, n * sizeof(cl_uint));
  });
  builder_.primitives().exclusive_scan(prefix, n, flag_total_);
  cl::checked("flagging the fmm nodes", [&] {
    mark_nodes_.setArg(0, static_cast<cl_uint>(nodes));
    mark_nodes_.setArg(1, static_cast<cl_uint>(n));
    mark_nodes_.setArg(2, tree_.node.buffer());
    mark_nodes_.setArg(3, prefix.buffer());
    mark_nodes_.setArg(4, flag_total_.buffer());
    mark_nodes_.setArg(5, node_active_.buffer());
    rt_->queue().enqueueNDRangeKernel(mark_nodes_, ::cl::NullRange, ::cl::NDRange(round_to(nodes, 64)),
                                      ::cl::NullRange);
  });
}

void FmmSolver::walk_levels(bool use_active, double G, cl::DeviceArray<cl_double4>& acc_pot) {
  const std::size_t nodes = tree_.n_nodes;
  auto& q = rt_->queue();
  cl::checked("preparing the fmm cells", [&] {
    // Args 0 and 1 (a level's nodes) are set per level.
    cl::set_args(cells_, cl_uint(0), cl_uint(0), tree_.node.buffer(), tree_.src.buffer(), tree_.src_half_eps.buffer(), cell_.buffer(),
                 quad_.buffer(), oct_.buffer(), size_.buffer(), parent_.buffer(), rec_.buffer(), quad_f_.buffer());
    enqueue_levels_bottom_up(q, cells_, tree_);  // children before parents
    q.enqueueFillBuffer(stats_.buffer(), cl_uint4{{0, 0, 0, 0}}, 0, nodes * sizeof(cl_uint4));
  });
  std::size_t widest = 1;
  for (std::size_t c : tree_.level_count) widest = std::max(widest, c);
  for (auto& items : items_)
    if (items.size() < 1024)
      items = cl::DeviceArray<cl_uint>(*rt_, std::max<std::size_t>(1024, config_.list_per_node * widest),
                                       "fmm pending sources");
  const std::size_t levels = tree_.level_first.size();
  if (items_used_.size() < levels) items_used_ = cl::DeviceArray<cl_uint>(*rt_, levels, "fmm pending list fills");
  const ::cl::NDRange local = single_item_groups_ ? ::cl::NDRange(1) : ::cl::NullRange;
  // The levels run back to back and their list fills are read once at the end: a level
  // whose deferred sources overflowed its list writes none (its children then take none
  // either), and the walk runs again whole, with the lists grown; each level's results
  // are rewritten from unchanged inputs, so a rerun changes nothing else.
  for (walk_passes_ = 1;; ++walk_passes_) {
    std::vector<cl_uint> used(levels);
    cl::checked("running the fmm walk", [&] {
      q.enqueueFillBuffer(items_used_.buffer(), cl_uint(0), 0, levels * sizeof(cl_uint));
      q.enqueueFillBuffer(items_[0].buffer(), cl_uint(0), 0, sizeof(cl_uint));  // level 0's list: the root
      for (std::size_t l = 0; l < levels; ++l) {
        const std::size_t count = tree_.level_count[l];
        auto& in = items_[l % 2];
        auto& out = items_[(l + 1) % 2];
        cl_uint a = 0;
        level_.setArg(a++, static_cast<cl_uint>(l));
        level_.setArg(a++, static_cast<cl_uint>(tree_.level_first[l]));
        level_.setArg(a++, static_cast<cl_uint>(count));
        level_.setArg(a++, tree_.node.buffer());
        level_.setArg(a++, parent_.buffer());
        level_.setArg(a++, cell_.buffer());
        level_.setArg(a++, quad_.buffer());
        level_.setArg(a++, oct_.buffer());
        level_.setArg(a++, size_.buffer());
        level_.setArg(a++, node_active_.buffer());
        level_.setArg(a++, local_.buffer());
        level_.setArg(a++, node_list_.buffer());
        level_.setArg(a++, in.buffer());
        level_.setArg(a++, static_cast<cl_uint>(in.size()));
        level_.setArg(a++, out.buffer());
        level_.setArg(a++, static_cast<cl_uint>(out.size()));
        level_.setArg(a++, items_used_.buffer());
        level_.setArg(a++, 1.0 / config_.theta);
        level_.setArg(a++, 1.0 / config_.target_theta);
        level_.setArg(a++, config_.soft_open);
        level_.setArg(a++, G);
        level_.setArg(a++, tree_.src.buffer());
        level_.setArg(a++, tree_.src_half_eps.buffer());
        level_.setArg(a++, tree_.order.buffer());
        level_.setArg(a++, use_active ? active_flag_.buffer() : dummy_.buffer());
        level_.setArg(a++, cl_int(use_active ? 1 : 0));
        level_.setArg(a++, acc_pot.buffer());
        level_.setArg(a++, stats_.buffer());
        level_.setArg(a++, rec_.buffer());
        level_.setArg(a++, quad_f_.buffer());
        const std::size_t global = single_item_groups_ ? count : round_to(count, 64);
        q.enqueueNDRangeKernel(level_, ::cl::NullRange, ::cl::NDRange(global), local);
      }
    });
    items_used_.read(*rt_, used.data(), levels);
    std::size_t needed = 0;
    bool overflowed = false;
    for (std::size_t l = 0; l < levels; ++l) {
      needed = std::max<std::size_t>(needed, used[l]);
      overflowed = overflowed || used[l] > items_[(l + 1) % 2].size();
    }
    if (!overflowed) break;
    // Below an overflowed level the counts are short (its children took no sources):
    // at least doubling keeps the passes few.
    for (auto& items : items_)
      if (items.size() < needed)
        items = cl::DeviceArray<cl_uint>(*rt_, std::max(needed + needed / 4, 2 * items.size()), "fmm pending sources");
  }
}

TreeStats FmmSolver::last_stats() {
  if (tree_.n_nodes == 0) return TreeStats::from_totals(tree_, 0, 0, 0);
  std::vector<cl_uint4> g(tree_.n_nodes);
  stats_.read(*rt_, g.data(), g.size());
  // Per node: particle pairs, M2L and M2P terms, and targets stored (fmm_level).
  double pp = 0, cells = 0, m2p = 0, targets = 0;
  for (const auto& k : g) {
    pp += k.s[0];
    cells += double(k.s[1]) + k.s[2];
    m2p += k.s[2];
    targets += k.s[3];
  }
  TreeStats stats = TreeStats::from_totals(tree_, pp, cells, targets);
  stats.target_expansions = targets > 0 ? m2p / targets : 0;
  return stats;
}

}  // namespace gcstream
