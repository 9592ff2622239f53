#include "gravity/tree_solver.h"

#include <stdexcept>
#include <vector>

#include "cl/error.h"
#include "cl/kernel_profile.h"
#include "io/checkpoint.h"

namespace gcstream {
namespace {

std::size_t round_to(std::size_t n, std::size_t m) { return (n + m - 1) / m * m; }

}  // namespace

TreeSolver::TreeSolver(std::shared_ptr<cl::Runtime> runtime, TreeConfig config)
    : rt_(std::move(runtime)),
      config_(config.resolved(rt_->info())),
      builder_(rt_, config_.sort_chunks) {
  if (!rt_->info().fp64)
    throw std::runtime_error("device " + rt_->info().name + " lacks cl_khr_fp64, which gcstream needs for particle state");
  build_walk_kernels();
}

void TreeSolver::build_walk_kernels() {
  const bool request_x86 = config_.rsqrt == "auto" || config_.rsqrt == "x86";
  std::string options = cl::rsqrt_options(config_.rsqrt, request_x86);
  options += " -DVW=" + std::to_string(config_.vector_width) + " -DNV=" + std::to_string(config_.group_vectors);
  const auto& program =
      rt_->program({"common.cl", "vector_math.cl", "tree_targets.cl", "tree_open_acc.cl", "tree_walk.cl"}, options);
  cl::checked("creating the tree walk kernels", [&] {
    mark_ = ::cl::Kernel(program, "tree_mark_targets");
    compact_ = ::cl::Kernel(program, "tree_compact_groups");
    walk_ = ::cl::Kernel(program, "tree_walk");
    store_open_acc_ = ::cl::Kernel(program, "tree_store_open_acc");
  });
  if (request_x86) {
    const bool x86 = cl::compiled_x86_rsqrt(*rt_, program);
    if (!x86 && config_.rsqrt == "x86")
      throw std::invalid_argument("tree rsqrt x86: the compiler of " + rt_->info().name +
                                  " has no x86 estimate at VW=" + std::to_string(config_.vector_width));
    config_.rsqrt = x86 ? "x86" : "rsqrt";
  }
  // The walk's private arrays grow with the group: fit the work group to the kernel.
  config_.walk_group = static_cast<unsigned>(cl::fit_work_group(walk_, rt_->info(), config_.walk_group));
  if (group_total_.size() == 0) group_total_ = cl::DeviceArray<cl_uint>(*rt_, 1, "tree active group count");
  if (no_open_acc_.size() == 0) {
    no_open_acc_ = cl::DeviceArray<cl_float>(*rt_, 1, "tree opening accelerations (unused)");
    no_open_acc_.write(*rt_, std::vector<cl_float>{0.0f});
  }
}

std::size_t TreeSolver::group_size() const {
  return std::size_t(config_.vector_width) * config_.group_vectors;
}

void TreeSolver::compute(const DeviceParticles& p, const ActiveSet& active, const Vec3& reference, double G,
                         cl::DeviceArray<cl_double4>& acc_pot) {
  if (p.n == 0 || active.count == 0) return;
  if (acc_pot.size() < p.n) throw std::logic_error("TreeSolver: acceleration buffer smaller than the particle set");
  if (config_.refit_subsets && !active.all && built_for_ != 0 && built_for_ == p.upload_id && tree_.n == p.n) {
    builder_.refit(p, reference, G, config_.theta, config_.bmax_opening, tree_);
  } else {
    built_for_ = 0;  // a failed build leaves no tree to refit
    builder_.build(p, reference, G, config_.leaf_size, config_.theta, config_.bmax_opening, tree_);
    built_for_ = p.upload_id;
  }
  if (relative()) {
    size_open_acc(p.n);
    if (active.all)
      cl::checked("keeping the tree's opening state", [&] {
        rt_->queue().enqueueCopyBuffer(open_acc_.buffer(), open_acc_at_full_.buffer(), 0, 0, p.n * sizeof(cl_float));
      });
  }
  const std::size_t n_groups = (p.n + group_size() - 1) / group_size();
  walk(active.all ? n_groups : select_groups(active), !active.all, acc_pot);
  if (relative()) store_open_acc(active, acc_pot);
}

void TreeSolver::size_open_acc(std::size_t n) {
  if (open_acc_.size() == n) return;
  open_acc_ = cl::DeviceArray<cl_float>(*rt_, n, "tree opening accelerations");
  open_acc_at_full_ = cl::DeviceArray<cl_float>(*rt_, n, "tree opening accelerations of the last full evaluation");
  cl::checked("clearing the tree's opening state", [&] {
    rt_->queue().enqueueFillBuffer(open_acc_.buffer(), cl_float(0), 0, n * sizeof(cl_float));
    rt_->queue().enqueueFillBuffer(open_acc_at_full_.buffer(), cl_float(0), 0, n * sizeof(cl_float));
  });
}

void TreeSolver::store_open_acc(const ActiveSet& active, const cl::DeviceArray<cl_double4>& acc_pot) {
  cl::checked("storing the tree's opening accelerations", [&] {
    store_open_acc_.setArg(0, static_cast<cl_uint>(active.count));
    store_open_acc_.setArg(1, active.all ? open_acc_.buffer() : active.index.buffer());
    store_open_acc_.setArg(2, cl_int(active.all ? 1 : 0));
    store_open_acc_.setArg(3, acc_pot.buffer());
    store_open_acc_.setArg(4, open_acc_.buffer());
    rt_->queue().enqueueNDRangeKernel(store_open_acc_, ::cl::NullRange, ::cl::NDRange(round_to(active.count, 64)),
                                      ::cl::NullRange);
  });
}

void TreeSolver::dump(io::Checkpoint& cp) const {
  if (!relative() || open_acc_at_full_.size() == 0) return;
  cp.per_particle_floats["TreeOpenAcc"] = open_acc_at_full_.read(*rt_);
}

void TreeSolver::restore(const io::Checkpoint& cp) {
  if (!relative() || !cp.per_particle_floats.count("TreeOpenAcc")) return;
  const std::vector<float>& a = cp.floats("TreeOpenAcc");
  size_open_acc(a.size());
  open_acc_.write(*rt_, a);
  open_acc_at_full_.write(*rt_, a);
}

std::size_t TreeSolver::select_groups(const ActiveSet& active) {
  const std::size_t n = tree_.n, n_groups = (n + group_size() - 1) / group_size();
  if (active_flag_.size() < n) active_flag_ = cl::DeviceArray<cl_uint>(*rt_, n, "tree active flags");
  if (group_flag_.size() < n_groups) {
    group_flag_ = cl::DeviceArray<cl_uint>(*rt_, n_groups, "tree group flags");
    group_list_ = cl::DeviceArray<cl_uint>(*rt_, n_groups, "tree active groups");
  }
  cl::checked("selecting the tree groups of the active particles", [&] {
    auto& q = rt_->queue();
    q.enqueueFillBuffer(active_flag_.buffer(), cl_uint(0), 0, n * sizeof(cl_uint));
    q.enqueueFillBuffer(group_flag_.buffer(), cl_uint(0), 0, n_groups * sizeof(cl_uint));
    mark_.setArg(0, static_cast<cl_uint>(active.count));
    mark_.setArg(1, active.index.buffer());
    mark_.setArg(2, tree_.rank.buffer());
    mark_.setArg(3, static_cast<cl_uint>(group_size()));
    mark_.setArg(4, active_flag_.buffer());
    mark_.setArg(5, group_flag_.buffer());
    q.enqueueNDRangeKernel(mark_, ::cl::NullRange, ::cl::NDRange(round_to(active.count, 64)), ::cl::NullRange);
  });
  // The group flags become offsets in place; each flagged group goes to its offset.
  builder_.primitives().exclusive_scan(group_flag_, n_groups, group_total_);
  cl::checked("selecting the tree groups of the active particles", [&] {
    compact_.setArg(0, static_cast<cl_uint>(n_groups));
    compact_.setArg(1, group_flag_.buffer());
    compact_.setArg(2, group_total_.buffer());
    compact_.setArg(3, group_list_.buffer());
    rt_->queue().enqueueNDRangeKernel(compact_, ::cl::NullRange, ::cl::NDRange(round_to(n_groups, 64)),
                                      ::cl::NullRange);
  });
  cl_uint total = 0;
  group_total_.read(*rt_, &total, 1);
  return total;
}

void TreeSolver::walk(std::size_t items, bool use_list, cl::DeviceArray<cl_double4>& acc_pot) {
  if (stats_.size() < items) stats_ = cl::DeviceArray<cl_uint4>(*rt_, items, "tree walk statistics");
  last_items_ = items;
  if (items == 0) return;
  cl::checked("running the tree walk", [&] {
    walk_.setArg(0, static_cast<cl_uint>(tree_.n));
    walk_.setArg(1, use_list ? group_list_.buffer() : tree_.order.buffer());
    walk_.setArg(2, cl_int(use_list ? 1 : 0));
    walk_.setArg(3, use_list ? active_flag_.buffer() : tree_.order.buffer());
    walk_.setArg(4, tree_.src.buffer());
    walk_.setArg(5, tree_.src_half_eps.buffer());
    walk_.setArg(6, tree_.order.buffer());
    walk_.setArg(7, tree_.cell_walk.buffer());
    walk_.setArg(8, tree_.cell_quad.buffer());
    walk_.setArg(9, static_cast<cl_float>(config_.soft_open));
    // Unread by the geometric walk (rel_scale 0), which still gets a float buffer: a
    // driver may treat a float* argument's contents as floats.
    walk_.setArg(10, relative() ? open_acc_.buffer() : no_open_acc_.buffer());
    const double rel_scale = relative() && config_.theta > 0 ? config_.alpha / (config_.theta * config_.theta) : 0.0;
    walk_.setArg(11, static_cast<cl_float>(rel_scale));
    walk_.setArg(12, acc_pot.buffer());
    walk_.setArg(13, stats_.buffer());
    walk_.setArg(14, static_cast<cl_uint>(items));
    // Items are independent (no barriers); on CPUs one item per group is one pool task.
    const std::size_t wg = config_.walk_group;
    rt_->queue().enqueueNDRangeKernel(walk_, ::cl::NullRange, ::cl::NDRange(round_to(items, wg)), ::cl::NDRange(wg));
  });
}

TreeStats TreeStats::from_totals(const DeviceTree& tree, double particle_total, double cell_total, double targets) {
  TreeStats s;
  s.nodes = tree.n_nodes;
  s.levels = tree.level_first.size();
  s.targets = static_cast<std::size_t>(targets);
  s.particle_interactions = targets > 0 ? particle_total / targets : 0;
  s.cell_interactions = targets > 0 ? cell_total / targets : 0;
  return s;
}

TreeStats TreeSolver::last_stats() {
  if (last_items_ == 0) return TreeStats::from_totals(tree_, 0, 0, 0);
  std::vector<cl_uint4> g(last_items_);
  stats_.read(*rt_, g.data(), last_items_);
  // Per walk item: the particle and cell interactions of each of its targets, and how many it stored.
  double pp = 0, pc = 0, targets = 0;
  for (const auto& k : g) {
    pp += double(k.s[2]) * k.s[0];
    pc += double(k.s[2]) * k.s[1];
    targets += k.s[2];
  }
  return TreeStats::from_totals(tree_, pp, pc, targets);
}

}  // namespace gcstream
