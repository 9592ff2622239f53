// gcstream bench direct: interactions per second of the direct-summation kernel on the
// chosen device, and of a straightforward single-threaded C++ loop, measured in one run.
#include <chrono>
#include <cmath>
#include <cstdio>

#include "cl/runtime.h"
#include "cli/bench_direct.h"
#include "cli/json_output.h"
#include "run/progress.h"
#include "gravity/direct_solver.h"
#include "units.h"
#include "util/median.h"
#include "util/rng.h"

namespace gcstream::cli {
namespace {

Particles random_cluster(std::size_t n, std::uint64_t seed) {
  Particles p;
  p.resize(n);
  Rng rng(seed);
  for (std::size_t i = 0; i < n; ++i) {
    p.pos[i] = {rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5};
    p.mass[i] = 5.0 + 745.0 * (i % 2);
    p.softening[i] = (i % 2) ? 0.02 : 0.002;
  }
  return p;
}

// The straightforward loop a user would write: float32, one target at a time.
// Times `targets` targets against all sources and returns interactions per second.
double cpu_loop_rate(const Particles& p, std::size_t targets, double G) {
  const std::size_t n = p.size();
  std::vector<float> x(n), y(n), z(n), m(n), h(n);
  for (std::size_t j = 0; j < n; ++j) {
    x[j] = static_cast<float>(p.pos[j].x);
    y[j] = static_cast<float>(p.pos[j].y);
    z[j] = static_cast<float>(p.pos[j].z);
    m[j] = static_cast<float>(G * p.mass[j]);
    h[j] = static_cast<float>(0.5 * p.softening[j]);
  }
  targets = std::min(targets, n);
  volatile float sink = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < targets; ++i) {
    float ax = 0, ay = 0, az = 0, pot = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const float dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i];
      const float e = h[i] + h[j];
      const float r2 = dx * dx + dy * dy + dz * dz + e * e;
      const float rinv = 1.0f / std::sqrt(r2);
      const float mr = m[j] * rinv;
      const float mr3 = mr * rinv * rinv;
      ax += mr3 * dx;
      ay += mr3 * dy;
      az += mr3 * dz;
      pot -= mr;
    }
    sink = sink + ax + ay + az + pot;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return static_cast<double>(targets) * static_cast<double>(n) / seconds;
}

}  // namespace

int run_bench_direct(const BenchDirectOptions& o) {
  auto rt = cl::Runtime::open(o.common.device);
  DirectKernelConfig config;
  if (o.variant == "vector") config.variant = DirectKernelConfig::Variant::vector;
  else if (o.variant == "tiled") config.variant = DirectKernelConfig::Variant::tiled;
  config.vector_width = o.vector_width;
  config.work_group_size = o.work_group_size;
  config.rsqrt = o.rsqrt;
  DirectSolver solver(rt, config);
  std::FILE* out = table_stream(o.common.json);
  std::fprintf(out, "device: %s (%s)\nkernel: %s\n", rt->info().name.c_str(), rt->info().platform.c_str(),
               solver.config().describe().c_str());
  std::fprintf(out, "%9s %14s %16s %14s %9s %8s\n", "N", "kernel [ms]", "interactions/s", "GFLOP/s (20/i)",
               "C++ loop", "speedup");

  nlohmann::json records = nlohmann::json::array();
  // Progress in pair interactions, the work that grows as N^2.
  double work = 0, done = 0;
  for (std::size_t n : o.sizes) work += static_cast<double>(n) * static_cast<double>(n);
  run::Progress progress(work);
  for (std::size_t n : o.sizes) {
    progress.update(done, "N = " + std::to_string(n));
    const Particles p = random_cluster(n, 42 + n);
    DeviceParticles dp(*rt, p);
    ActiveSet all = ActiveSet::everyone(*rt, n);
    cl::DeviceArray<cl_double4> acc(*rt, n, "accelerations");
    std::vector<double> times;
    for (int r = 0; r < o.common.warmup + o.common.repeats; ++r) {
      solver.compute(dp, all, {}, units::G, acc);
      const double t = solver.last_kernel_seconds();
      if (r >= o.common.warmup) times.push_back(t);
    }
    const double t = median(times);
    const double rate = static_cast<double>(n) * static_cast<double>(n) / t;
    const double cpu_rate = o.cpu_targets > 0 ? cpu_loop_rate(p, o.cpu_targets, units::G) : 0.0;
    progress.clear();
    done += static_cast<double>(n) * static_cast<double>(n);
    std::fprintf(out, "%9zu %14.3f %16.4g %14.1f %9.3g %8.1f\n", n, t * 1e3, rate, rate * 20e-9, cpu_rate,
                 cpu_rate > 0 ? rate / cpu_rate : 0.0);
    records.push_back({{"benchmark", "direct"},
                       {"n", n},
                       {"interactions_per_second", rate},
                       {"kernel_seconds_median", t},
                       {"kernel_seconds", times},
                       {"gflops_at_20_per_interaction", rate * 20e-9},
                       {"cpu_loop_interactions_per_second", cpu_rate},
                       {"cpu_loop_targets", std::min(o.cpu_targets, n)},
                       {"speedup_over_cpu_loop", cpu_rate > 0 ? rate / cpu_rate : 0.0},
                       {"device", rt->info().name},
                       {"platform", rt->info().platform},
                       {"kernel", solver.config().describe()},
                       {"repeats", o.common.repeats},
                       {"warmup", o.common.warmup}});
  }
  progress.finish();
  write_json(o.common.json, records);
  return 0;
}

}  // namespace gcstream::cli
