#include "support/force_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "gravity/direct_reference.h"
#include "support/test_runtime.h"
#include "util/rng.h"

namespace gcstream::test {

std::string ForceErrors::summary() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "acc rel err max %.2e median %.2e p99 %.2e; pot rel err max %.2e", max_acc,
                median_acc, p99_acc, max_pot);
  return buf;
}

std::vector<cl_double4> device_forces(ForceSolver& solver, const Particles& p, double G,
                                      const std::vector<std::uint32_t>& targets) {
  return device_forces(*runtime(), solver, p, G, targets);
}

std::vector<cl_double4> device_forces(cl::Runtime& rt, ForceSolver& solver, const Particles& p, double G,
                                      const std::vector<std::uint32_t>& targets) {
  DeviceParticles dp(rt, p);
  cl::DeviceArray<cl_double4> acc(rt, p.size(), "test accelerations");
  std::vector<cl_double4> zero(p.size(), cl_double4{{0, 0, 0, 0}});
  acc.write(rt, zero);
  const ActiveSet active = targets.empty() ? ActiveSet::everyone(rt, p.size()) : ActiveSet::subset(rt, targets);
  solver.compute(dp, active, {}, G, acc);
  return acc.read(rt);
}

ForceErrors errors_on_sample(const std::vector<cl_double4>& got, const Particles& p, double G,
                             const std::vector<std::uint32_t>& sample) {
  const auto ref = direct_sum_reference(p, G, sample);
  ForceErrors e;
  std::vector<double> acc_err;
  for (std::size_t k = 0; k < ref.acc.size(); ++k) {
    const auto& g = got[sample.empty() ? k : sample[k]];
    const double aref = norm(ref.acc[k]);
    const double da = norm(Vec3{g.s[0], g.s[1], g.s[2]} - ref.acc[k]);
    // A NaN from the device counts as an infinite error (std::max and sort would drop it).
    const auto finite_or_inf = [](double x) { return std::isfinite(x) ? x : INFINITY; };
    acc_err.push_back(finite_or_inf(aref > 0 ? da / aref : (da == 0 ? 0.0 : INFINITY)));
    const double pref = std::fabs(ref.pot[k]), dp = std::fabs(g.s[3] - ref.pot[k]);
    e.max_pot = std::max(e.max_pot, finite_or_inf(pref > 0 ? dp / pref : (dp == 0 ? 0.0 : INFINITY)));
  }
  std::sort(acc_err.begin(), acc_err.end());
  if (!acc_err.empty()) {
    e.max_acc = acc_err.back();
    e.median_acc = acc_err[acc_err.size() / 2];
    e.p99_acc = acc_err[std::min(acc_err.size() - 1, static_cast<std::size_t>(0.99 * acc_err.size()))];
  }
  return e;
}

ForceErrors compare_with_reference(ForceSolver& solver, const Particles& p, double G,
                                   const std::vector<std::uint32_t>& targets) {
  return errors_on_sample(device_forces(solver, p, G, targets), p, G, targets);
}

std::vector<std::uint32_t> first_n(std::size_t n) {
  std::vector<std::uint32_t> v(n);
  for (std::uint32_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

std::size_t bitwise_differences(const std::vector<cl_double4>& a, const std::vector<cl_double4>& b,
                                const std::vector<std::uint32_t>& among) {
  if (a.size() != b.size() && among.empty()) return std::max(a.size(), b.size());
  std::size_t differ = 0;
  const auto differs = [&](std::size_t i) { return std::memcmp(&a[i], &b[i], sizeof(cl_double4)) != 0; };
  if (among.empty())
    for (std::size_t i = 0; i < a.size(); ++i) differ += differs(i);
  else
    for (auto i : among) differ += differs(i);
  return differ;
}

Particles mixed_particles(std::size_t n, std::uint64_t seed) {
  Particles p;
  p.resize(n);
  const Vec3 centres[3] = {{0, 0, 0}, {0.3, -0.1, 0.05}, {-0.2, 0.25, -0.1}};
  const double scales[3] = {0.05, 0.2, 0.5};
  for (std::size_t i = 0; i < n; ++i) {
    Rng rng(seed, i);
    const int c = static_cast<int>(rng.uniform() * 3) % 3;
    // Plummer-like radius from the inverse cumulative mass, random direction.
    const double m = 0.98 * rng.uniform_open();
    const double r = scales[c] / std::sqrt(std::pow(m, -2.0 / 3.0) - 1.0);
    const double cz = 2 * rng.uniform() - 1, ph = 2 * M_PI * rng.uniform();
    const double sz = std::sqrt(1 - cz * cz);
    p.pos[i] = centres[c] + Vec3{r * sz * std::cos(ph), r * sz * std::sin(ph), r * cz};
    p.vel[i] = {0, 0, 0};
    p.mass[i] = 1.0 + 999.0 * rng.uniform();
    p.softening[i] = rng.uniform() < 0.5 ? 0.002 : 0.02;
  }
  return p;
}

}  // namespace gcstream::test
