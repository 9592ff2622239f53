// The cell-cell solver between rebuilds: an active subset after a drift refits the last
// tree only when it is small, since a refit cell's local expansion errs in step with its
// particles' velocities, which feeds the energy; larger subsets rebuild. The tree's walk,
// which refits for any subset, against the same measure.
#include <catch2/catch.hpp>
#include <cstdio>

#include "gravity/direct_reference.h"
#include "gravity/fmm_solver.h"
#include "gravity/tree_solver.h"
#include "support/force_check.h"
#include "support/test_runtime.h"
#include "tree_bodies.h"
#include "units.h"

using namespace gcstream;

namespace {

// The run's defaults (Gravity:fmm_theta, fmm_target_theta).
FmmConfig run_fmm(double refit_max_fraction) {
  FmmConfig c;
  c.theta = 1.0, c.target_theta = 0.7;
  c.refit_max_fraction = refit_max_fraction;
  return c;
}

// sum m v . (a - a_ref) / sum m |v| |a_ref| over the targets: the error that the force
// errors make in the energy's rate of change, relative to its scale.
double power_bias(const std::vector<cl_double4>& got, const Particles& p, const std::vector<std::uint32_t>& targets,
                  const ReferenceForces& ref) {
  double num = 0, den = 0;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const std::uint32_t i = targets[k];
    const Vec3 a{got[i].s[0], got[i].s[1], got[i].s[2]};
    num += p.mass[i] * dot(p.vel[i], a - ref.acc[k]);
    den += p.mass[i] * norm(p.vel[i]) * norm(ref.acc[k]);
  }
  return num / den;
}

// A GC in a subhalo, forces on everyone, then 1 Myr of straight drift (written as the
// drift kernel writes it, so a solver may refit), then the forces on `targets`.
struct DriftedBody {
  Particles before = test::king_in_subhalo(1000, 20000, 53), after = before;
  DriftedBody() {
    for (std::size_t i = 0; i < after.size(); ++i) after.pos[i] += 0.00102 * after.vel[i];
  }
  std::vector<cl_double4> subset_forces(ForceSolver& fmm, const std::vector<std::uint32_t>& targets) const {
    auto& rt = *test::runtime();
    DeviceParticles dp(rt, before);
    gcstream::cl::DeviceArray<cl_double4> acc(rt, before.size(), "test accelerations");
    fmm.compute(dp, ActiveSet::everyone(rt, before.size()), {}, units::G, acc);
    std::vector<cl_double4> x(after.size());
    for (std::size_t i = 0; i < after.size(); ++i) x[i] = cl_double4{{after.pos[i].x, after.pos[i].y, after.pos[i].z, 0.0}};
    dp.pos.write(rt, x);
    fmm.compute(dp, ActiveSet::subset(rt, targets), {}, units::G, acc);
    return acc.read(rt);
  }
};

std::vector<std::uint32_t> every_tenth(std::size_t n, bool taken) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < n; ++i)
    if ((i % 10 == 0) == taken) out.push_back(i);
  return out;
}

}  // namespace

TEST_CASE("fmm rebuilds for a large subset after a drift: no velocity bias from a refit tree", "[tree][fmm]") {
  const DriftedBody body;
  const auto most = every_tenth(body.after.size(), false);  // 9 in 10: a long-level run's odd-Myr subsets
  const auto ref = direct_sum_reference(body.after, units::G, most);
  FmmSolver by_default(test::runtime(), run_fmm(FmmConfig{}.refit_max_fraction));
  const auto got = body.subset_forces(by_default, most);
  // Rebuilt: the forces of a fresh full evaluation at the drifted positions, bit for bit.
  FmmSolver fresh(test::runtime(), run_fmm(FmmConfig{}.refit_max_fraction));
  CHECK(test::bitwise_differences(got, test::device_forces(fresh, body.after, units::G), most) == 0);
  // Why: the same subset on the refitted tree has the rebuilt one's force errors but a
  // tenfold velocity bias (1.5e-4 against 1.3e-5 here; SCu's energy grew with it).
  FmmSolver refitting(test::runtime(), run_fmm(1.0));
  const auto refit = body.subset_forces(refitting, most);
  const auto e_rebuilt = test::errors_on_sample(got, body.after, units::G, most);
  const auto e_refit = test::errors_on_sample(refit, body.after, units::G, most);
  const double bias_rebuilt = power_bias(got, body.after, most, ref), bias_refit = power_bias(refit, body.after, most, ref);
  std::printf("fmm    9/10 subset after 1 Myr: rebuilt %s, power bias %.2e; refitted %s, power bias %.2e\n",
              e_rebuilt.summary().c_str(), bias_rebuilt, e_refit.summary().c_str(), bias_refit);
  CHECK(e_refit.median_acc <= 1.5 * e_rebuilt.median_acc);
  CHECK(std::fabs(bias_rebuilt) < 3e-5);
  CHECK(std::fabs(bias_refit) > 3 * std::fabs(bias_rebuilt));
}

TEST_CASE("fmm refits for a small subset after a drift (a GC's fine levels) and keeps its accuracy", "[tree][fmm]") {
  const DriftedBody body;
  const auto few = every_tenth(body.after.size(), true);  // 1 in 10, under refit_max_fraction
  FmmSolver by_default(test::runtime(), run_fmm(FmmConfig{}.refit_max_fraction));
  const auto got = body.subset_forces(by_default, few);
  FmmSolver fresh(test::runtime(), run_fmm(FmmConfig{}.refit_max_fraction));
  const auto rebuilt = test::device_forces(fresh, body.after, units::G);
  CHECK(test::bitwise_differences(got, rebuilt, few) > 0);  // refitted, not rebuilt
  const auto e_refit = test::errors_on_sample(got, body.after, units::G, few);
  const auto e_rebuilt = test::errors_on_sample(rebuilt, body.after, units::G, few);
  std::printf("fmm    1/10 subset after 1 Myr: refitted %s; rebuilt %s\n", e_refit.summary().c_str(),
              e_rebuilt.summary().c_str());
  CHECK(e_refit.median_acc <= 1.5 * e_rebuilt.median_acc);
  CHECK(e_refit.p99_acc <= 1.5 * e_rebuilt.p99_acc);
}

TEST_CASE("the tree refits for any subset after a drift: its velocity bias stays below the fmm's rebuilt one", "[tree]") {
  // The particle-cell walk has no target-side expansion (the fmm's refit bias comes from
  // its local expansions): a refit costs the tree some bias (-7.8e-6 here against 1.2e-6
  // rebuilt), below what the fmm's rebuilt tree gives (1.3e-5), which SCu's energy
  // accepts. The run's tree: relative opening, theta 1.0, alpha 0.02.
  const DriftedBody body;
  const auto most = every_tenth(body.after.size(), false);
  const auto ref = direct_sum_reference(body.after, units::G, most);
  TreeConfig c;
  c.opening = "relative", c.theta = 1.0, c.alpha = 0.02;
  TreeConfig rebuild = c;
  rebuild.refit_subsets = false;
  TreeSolver refitting(test::runtime(), c), rebuilding(test::runtime(), rebuild);
  const auto refit = body.subset_forces(refitting, most), rebuilt = body.subset_forces(rebuilding, most);
  CHECK(test::bitwise_differences(refit, rebuilt, most) > 0);  // the refit did refit
  const double bias_refit = power_bias(refit, body.after, most, ref), bias_rebuilt = power_bias(rebuilt, body.after, most, ref);
  const auto e_refit = test::errors_on_sample(refit, body.after, units::G, most);
  const auto e_rebuilt = test::errors_on_sample(rebuilt, body.after, units::G, most);
  std::printf("tree   9/10 subset after 1 Myr: refitted %s, power bias %.2e; rebuilt %s, power bias %.2e\n",
              e_refit.summary().c_str(), bias_refit, e_rebuilt.summary().c_str(), bias_rebuilt);
  CHECK(e_refit.median_acc <= 1.5 * e_rebuilt.median_acc);
  CHECK(std::fabs(bias_refit) < 3e-5);
}
