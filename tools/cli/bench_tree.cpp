// gcstream bench tree: seconds per force evaluation (build + moments + walk) of every
// tree solver side by side (the particle-cell walk "tree", the cell-cell "fmm"),
// interactions per particle and relative acceleration errors against a double
// direct sum on a random sample, per opening angle, on the standard test bodies;
// plus the cost of forces on the GC's 1e4 particles alone. With --alphas, the tree also
// under the relative opening criterion: its |a_old| comes from the untimed first
// (geometric) evaluation and then from each previous one, of the same positions.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>

#include <sys/resource.h>

#include "cl/runtime.h"
#include "cli/bench_tree.h"
#include "cli/json_output.h"
#include "ic/dehnen_sphere.h"
#include "ic/king.h"
#include "run/progress.h"
#include "gravity/direct_reference.h"
#include "gravity/fmm_solver.h"
#include "gravity/tree_solver.h"
#include "units.h"
#include "util/median.h"
#include "util/rng.h"

namespace gcstream::cli {
namespace {

constexpr std::size_t gc_stars = 10000;

double scale_radius(double m0) { return m0 == 1e8 ? 0.75 : m0 == 1e9 ? 1.6 : 0.75 * std::cbrt(m0 / 1e8); }

// The GC first (indices [0, 1e4)), then the subhalo.
Particles standard_body(double m0, double gamma) {
  Particles p = ic::sample(ic::KingModel(ic::KingParams{}), 1, gc_stars);
  for (auto& x : p.pos) x += Vec3{0.5, 0, 0};
  ic::DehnenSphereParams d;
  d.mass = m0;
  d.r0 = scale_radius(m0);
  d.gamma = gamma;
  const Particles dm = ic::sample_dehnen_sphere(d, 2).particles;
  for (std::size_t i = 0; i < dm.size(); ++i) p.push_back(dm.pos[i], dm.vel[i], dm.mass[i], dm.softening[i]);
  return p;
}

std::vector<std::uint32_t> random_sample(std::size_t n, std::size_t count) {
  std::vector<std::uint32_t> t(n);
  std::iota(t.begin(), t.end(), 0u);
  count = std::min(count, n);
  Rng rng(77);
  for (std::size_t i = 0; i < count; ++i) std::swap(t[i], t[i + rng.next_u64() % (n - i)]);
  t.resize(count);
  return t;
}

// The host reference on both halves of the sample at once (it dominates set-up time).
ReferenceForces reference(const Particles& p, const std::vector<std::uint32_t>& sample) {
  const std::size_t half = sample.size() / 2;
  const std::vector<std::uint32_t> a(sample.begin(), sample.begin() + half), b(sample.begin() + half, sample.end());
  ReferenceForces ra, rb;
  std::thread t([&] { ra = direct_sum_reference(p, units::G, a); });
  rb = direct_sum_reference(p, units::G, b);
  t.join();
  ra.acc.insert(ra.acc.end(), rb.acc.begin(), rb.acc.end());
  ra.pot.insert(ra.pot.end(), rb.pot.begin(), rb.pot.end());
  return ra;
}

// CPU seconds of this process (all PoCL threads): a check on wall times when other
// work shares the cores.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Median wall-clock seconds of f() (to completion on the device); *cpu gets the median CPU seconds.
template <class F>
double median_seconds(cl::Runtime& rt, const BenchCommon& c, F&& f, double* cpu = nullptr) {
  std::vector<double> times, cpus;
  for (int r = 0; r < c.warmup + c.repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    f();
    rt.finish();
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r >= c.warmup) times.push_back(t), cpus.push_back(cpu_seconds() - c0);
  }
  if (cpu) *cpu = median(cpus);
  return median(times);
}

struct Percentiles {
  double median = 0, p99 = 0, max = 0;
};

Percentiles acc_errors(const std::vector<cl_double4>& got, const std::vector<std::uint32_t>& sample,
                       const ReferenceForces& ref) {
  std::vector<double> e;
  for (std::size_t k = 0; k < sample.size(); ++k) {
    const auto& g = got[sample[k]];
    e.push_back(norm(Vec3{g.s[0], g.s[1], g.s[2]} - ref.acc[k]) / norm(ref.acc[k]));
  }
  std::sort(e.begin(), e.end());
  if (e.empty()) return {};
  return {e[e.size() / 2], e[std::min(e.size() - 1, static_cast<std::size_t>(0.99 * e.size()))], e.back()};
}

// One solver at one accuracy setting, as the table and JSON report it.
struct Row {
  std::string solver, config, opening = "geometric";
  double theta = 0, alpha = 0, target_theta = 0, full = 0, full_cpu = 0, build = 0, active = 0, active_rebuilt = 0;
  TreeStats stats;
  Percentiles err, gc_err;
};

struct BodyCase {
  const DeviceParticles& dp;
  const ActiveSet &all, &gc_set, &one_set;
  const std::vector<std::uint32_t>& sample;
  const std::vector<std::uint32_t>& gc_sample;
  const ReferenceForces &ref, &gc_ref;
  cl::DeviceArray<cl_double4>& acc;
};

// Times a solver (full evaluation, the GC subset on the refitted tree) and a copy that
// rebuilds for every subset (the build alone: a one-particle subset).
template <class Solver>
Row measure(cl::Runtime& rt, const BenchCommon& common, Solver& solver, Solver& rebuilding, const BodyCase& b,
            double theta) {
  Row r;
  r.solver = solver.name();
  r.config = solver.config().describe();
  r.theta = theta;
  const Vec3 origin{};
  if constexpr (std::is_same_v<Solver, TreeSolver>) {
    if (solver.config().opening == "relative") {
      r.opening = "relative";
      r.alpha = solver.config().alpha;
      solver.compute(b.dp, b.all, origin, units::G, b.acc);  // |a_old| for the timed ones
    }
  }
  r.full = median_seconds(rt, common, [&] { solver.compute(b.dp, b.all, origin, units::G, b.acc); }, &r.full_cpu);
  r.stats = solver.last_stats();
  const auto full_acc = b.acc.read(rt);
  r.err = acc_errors(full_acc, b.sample, b.ref);
  r.gc_err = acc_errors(full_acc, b.gc_sample, b.gc_ref);
  r.active = median_seconds(rt, common, [&] { solver.compute(b.dp, b.gc_set, origin, units::G, b.acc); });
  r.build = median_seconds(rt, common, [&] { rebuilding.compute(b.dp, b.one_set, origin, units::G, b.acc); });
  r.active_rebuilt = median_seconds(rt, common, [&] { rebuilding.compute(b.dp, b.gc_set, origin, units::G, b.acc); });
  return r;
}

}  // namespace

int run_bench_tree(const BenchTreeOptions& o) {
  for (const auto& s : o.solvers)
    if (s != "tree" && s != "fmm") throw std::invalid_argument("bench tree: --solvers takes tree and fmm, not '" + s + "'");
  auto rt = cl::Runtime::open(o.common.device);
  std::FILE* out = table_stream(o.common.json);
  std::fprintf(out, "device: %s (%s)\n", rt->info().name.c_str(), rt->info().platform.c_str());
  // The options both solvers take (TreeConfig or FmmConfig), over that solver's defaults.
  auto with_shared_options = [&](auto c, double theta) {
    c.theta = theta;
    if (o.leaf_size > 0) c.leaf_size = o.leaf_size;
    if (o.soft_open >= 0) c.soft_open = o.soft_open;
    return c;
  };
  auto tree_config = [&](double theta, double alpha) {
    TreeConfig c = with_shared_options(TreeConfig{}, theta);
    if (alpha > 0) c.opening = "relative", c.alpha = alpha;
    if (o.group_vectors > 0) c.group_vectors = o.group_vectors;
    c.vector_width = o.vector_width;
    c.bmax_opening = o.bmax_opening;
    return c;
  };
  auto fmm_config = [&](double theta, double target_theta) {
    FmmConfig c = with_shared_options(FmmConfig{}, theta);
    if (target_theta > 0) c.target_theta = target_theta;
    if (o.fmm_order > 0) c.order = o.fmm_order;
    if (o.fmm_source_order > 0) c.source_order = o.fmm_source_order;
    return c;
  };
  auto runs = [&](const std::string& s) { return std::count(o.solvers.begin(), o.solvers.end(), s) > 0; };
  if (runs("tree"))
    std::fprintf(out, "solver: %s, theta per row\n", TreeSolver(rt, tree_config(0.9, 0)).config().describe().c_str());
  if (runs("fmm"))
    std::fprintf(out, "solver: %s, theta per row\n", FmmSolver(rt, fmm_config(0.5, 0)).config().describe().c_str());
  nlohmann::json records = nlohmann::json::array();
  // Progress in cases (subhalo mass x theta) weighted by particle number.
  std::vector<double> tree_alphas{0};  // 0: geometric
  std::vector<double> fmm_targets = o.fmm_target_thetas;
  if (fmm_targets.empty()) fmm_targets.push_back(0);  // 0: the solver's default
  tree_alphas.insert(tree_alphas.end(), o.alphas.begin(), o.alphas.end());
  const double per_body = static_cast<double>((runs("tree") ? o.thetas.size() * tree_alphas.size() : 0) +
                                              (runs("fmm") ? o.fmm_thetas.size() * fmm_targets.size() : 0));
  double work = 0, done = 0;
  for (double m0 : o.sizes) work += m0 * per_body;
  run::Progress progress(work);
  char what[64];
  for (double m0 : o.sizes) {
    std::snprintf(what, sizeof what, "M0 = %.3g: reference forces", m0);
    progress.update(done, what);
    const Particles p = standard_body(m0, o.gamma);
    const std::size_t n = p.size();
    const auto sample = random_sample(n, o.sample);
    const auto t0 = std::chrono::steady_clock::now();
    const ReferenceForces ref = reference(p, sample);
    // The GC stars apart: their errors are coherent (the subhalo's pull on the cluster).
    std::vector<std::uint32_t> gc_sample;
    for (std::uint32_t i = 0; i < gc_stars; i += 10) gc_sample.push_back(i);
    const ReferenceForces gc_ref = reference(p, gc_sample);
    const double ref_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    progress.clear();
    std::fprintf(out, "\nbody: King GC 1e4 x 5 Msun at 0.5 kpc in a Dehnen gamma=%g subhalo M0=%.3g, r0=%.3g kpc: N=%zu "
                      "(reference on %zu particles: %.1f s)\n",
                 o.gamma, m0, scale_radius(m0), n, sample.size(), ref_s);
    std::fprintf(out, "%6s %6s %6s %6s %10s %10s %10s %12s %8s %8s %10s %10s %10s %11s %8s %11s %10s\n", "solver",
                 "theta", "alpha", "t.th", "s/eval", "cpu s/eval", "build [s]", "interact/p", "(pp", "pc)", "median", "p99", "max", "GC 1e4 [s]",
                 "GC/full", "GC rebuilt", "GC median");
    DeviceParticles dp(*rt, p);
    const ActiveSet all = ActiveSet::everyone(*rt, n);
    std::vector<std::uint32_t> gc(gc_stars), one{0};
    std::iota(gc.begin(), gc.end(), 0u);
    const ActiveSet gc_set = ActiveSet::subset(*rt, gc), one_set = ActiveSet::subset(*rt, one);
    cl::DeviceArray<cl_double4> acc(*rt, n, "tree accelerations");
    const BodyCase body{dp, all, gc_set, one_set, sample, gc_sample, ref, gc_ref, acc};
    auto report = [&](const Row& r) {
      progress.clear();
      done += m0;
      char alpha[16] = "-";
      if (r.opening == "relative") std::snprintf(alpha, sizeof alpha, "%.4g", r.alpha);
      char target[16] = "-";
      if (r.solver == "fmm") std::snprintf(target, sizeof target, "%.2f", r.target_theta);
      std::fprintf(out, "%6s %6.2f %6s %6s %10.4f %10.4f %10.4f %12.0f %8.0f %8.0f %10.2e %10.2e %10.2e %11.4f %8.2f %11.4f %10.2e\n",
                   r.solver.c_str(), r.theta, alpha, target, r.full, r.full_cpu, r.build, r.stats.interactions(),
                   r.stats.particle_interactions, r.stats.cell_interactions, r.err.median, r.err.p99, r.err.max,
                   r.active, r.active / r.full, r.active_rebuilt, r.gc_err.median);
      std::fflush(out);
      // Today's keys, one record per solver and theta; `solver` tells them apart.
      records.push_back({{"benchmark", "tree"},
                         {"solver", r.solver},
                         {"subhalo_mass", m0},
                         {"subhalo_gamma", o.gamma},
                         {"n", n},
                         {"theta", r.theta},
                         {"opening", r.opening},
                         {"alpha", r.alpha},
                         {"target_theta", r.target_theta},
                         {"seconds_per_evaluation", r.full},
                         {"cpu_seconds_per_evaluation", r.full_cpu},
                         {"build_seconds", r.build},
                         {"interactions_per_particle", r.stats.interactions()},
                         {"particle_interactions_per_particle", r.stats.particle_interactions},
                         {"cell_interactions_per_particle", r.stats.cell_interactions},
                         {"target_expansions_per_particle", r.stats.target_expansions},
                         {"nodes", r.stats.nodes},
                         {"levels", r.stats.levels},
                         {"median_error", r.err.median},
                         {"p99_error", r.err.p99},
                         {"max_error", r.err.max},
                         {"error_sample", sample.size()},
                         {"gc_median_error", r.gc_err.median},
                         {"gc_p99_error", r.gc_err.p99},
                         {"active_particles", gc_stars},
                         {"active_seconds", r.active},
                         {"active_fraction", r.active / r.full},
                         {"active_seconds_rebuilt", r.active_rebuilt},
                         {"config", r.config},
                         {"device", rt->info().name},
                         {"platform", rt->info().platform},
                         {"repeats", o.common.repeats},
                         {"warmup", o.common.warmup}});
    };
    for (const auto& name : o.solvers) {
      for (double theta : name == "tree" ? o.thetas : o.fmm_thetas) {
        std::snprintf(what, sizeof what, "M0 = %.3g, %s theta = %.2f", m0, name.c_str(), theta);
        progress.update(done, what);
        if (name == "tree") {
          for (double alpha : tree_alphas) {
            TreeConfig c = tree_config(theta, alpha), rebuild = c;
            rebuild.refit_subsets = false;
            TreeSolver solver(rt, c), rebuilding(rt, rebuild);
            report(measure(*rt, o.common, solver, rebuilding, body, theta));
          }
        } else {
          for (double target_theta : fmm_targets) {
            FmmConfig c = fmm_config(theta, target_theta), rebuild = c;
            rebuild.refit_max_fraction = 0;
            FmmSolver solver(rt, c), rebuilding(rt, rebuild);
            Row r = measure(*rt, o.common, solver, rebuilding, body, theta);
            r.target_theta = c.target_theta;
            report(r);
          }
        }
      }
    }
  }
  progress.finish();
  write_json(o.common.json, records);
  return 0;
}

}  // namespace gcstream::cli
