// The tree and direct solvers against the double-precision host sum on the test bodies:
// the direct kernel to float precision, the tree and the fmm to the percentiles
// (median <= 1e-3, 99th percentile <= 1e-2 at the default theta).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cstdio>
#include <functional>
#include <vector>

#include "gravity/direct_solver.h"
#include "gravity/fmm_solver.h"
#include "gravity/tree_solver.h"
#include "support/force_check.h"
#include "support/test_runtime.h"
#include "tree_bodies.h"
#include "units.h"

using namespace gcstream;

namespace {

struct Body {
  const char* name;
  std::function<Particles()> make;
};

std::vector<Body> bodies() {
  return {
      {"Plummer N=4000", [] { return test::plummer_body(4000, 1); }},
      {"Dehnen gamma=0 N=20000", [] { return test::dehnen_body(0.0, 20000, 2); }},
      {"Dehnen gamma=1 N=20000", [] { return test::dehnen_body(1.0, 20000, 3); }},
      {"King GC 2000 in subhalo 20000", [] { return test::king_in_subhalo(2000, 20000, 4); }},
      {"thin disk N=10000", [] { return test::thin_disk(10000, 5); }},
      {"identical positions N=3000", [] { return test::with_coincident(3000, 6); }},
      {"mixed N=1", [] { return test::mixed_particles(1, 7); }},
      {"mixed N=2", [] { return test::mixed_particles(2, 8); }},
      {"mixed N=3", [] { return test::mixed_particles(3, 9); }},
      {"mixed N=1000", [] { return test::mixed_particles(1000, 10); }},
      {"mixed N=30000", [] { return test::mixed_particles(30000, 11); }},
  };
}

}  // namespace

TEST_CASE("tree, fmm and direct solvers agree with the host direct sum on every test body", "[tree][direct][fmm]") {
  auto rt = test::runtime();
  DirectSolver direct(rt);
  TreeSolver tree(rt);
  FmmSolver fmm(rt);
  for (const auto& body : bodies()) {
    const Particles p = body.make();
    const auto sample = test::sample_indices(p.size(), 1000, 42);
    for (ForceSolver* solver :
         {static_cast<ForceSolver*>(&direct), static_cast<ForceSolver*>(&tree), static_cast<ForceSolver*>(&fmm)}) {
      const auto e = test::errors_on_sample(test::device_forces(*solver, p, units::G), p, units::G, sample);
      std::printf("%-6s %-32s %s\n", solver->name().c_str(), body.name, e.summary().c_str());
      INFO(solver->name() << " " << body.name << ": " << e.summary());
      if (solver == &direct || p.size() <= 3) {
        CHECK(e.max_acc < 1e-4);  // exact up to float rounding (the trees open everything at N <= 3)
        CHECK(e.max_pot < 1e-5);
      } else {
        CHECK(e.median_acc <= 1e-3);
        CHECK(e.p99_acc <= 1e-2);
        // fmm: 1.4e-3 on the Dehnen gamma=1 body at its default (median ~2e-4).
        CHECK(e.max_pot < (solver == &fmm ? 3e-3 : 1e-3));
      }
    }
  }
}

TEST_CASE("tree forces do not depend on the reference point beyond float rounding", "[tree]") {
  // A GC-sized clump: its tree forces at the origin, and moved 60 kpc out (as in a run)
  // with the reference point moved along, agree to float rounding, far below the
  // tree's own error; the test can tell, because the reference left at the origin,
  // 60 kpc away, costs float32 precision.
  auto rt = test::runtime();
  TreeSolver solver(rt);
  Particles p = test::mixed_particles(3000, 12);
  for (auto& x : p.pos) x = 0.05 * x;
  const Vec3 shift{60.0, 0.0, 0.0};
  Particles moved = p;
  for (auto& x : moved.pos) x += shift;
  auto forces = [&](const Particles& q, const Vec3& reference) {
    DeviceParticles dp(*rt, q);
    gcstream::cl::DeviceArray<cl_double4> acc(*rt, q.size(), "acc");
    solver.compute(dp, ActiveSet::everyone(*rt, q.size()), reference, units::G, acc);
    return acc.read(*rt);
  };
  const auto at_origin = forces(p, {}), local = forces(moved, shift + Vec3{0.01, -0.02, 0.005}),
             distant = forces(moved, {});
  auto median_difference = [&](const std::vector<cl_double4>& a) {
    std::vector<double> d(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3 u{a[i].s[0], a[i].s[1], a[i].s[2]}, v{at_origin[i].s[0], at_origin[i].s[1], at_origin[i].s[2]};
      d[i] = norm(u - v) / norm(v);
    }
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    return d[d.size() / 2];
  };
  const double d_local = median_difference(local), d_distant = median_difference(distant);
  const auto e = test::errors_on_sample(local, moved, units::G, test::sample_indices(p.size(), 3000, 1));
  std::printf("tree   60 kpc clump: median change against the clump at the origin %.2e with a local reference, "
              "%.2e with the reference 60 kpc away; local-reference errors %s\n",
              d_local, d_distant, e.summary().c_str());
  CHECK(d_local < 1e-6);
  CHECK(d_distant > 10 * d_local);
  CHECK(e.median_acc <= 1e-3);
  CHECK(e.p99_acc <= 1e-2);
}
