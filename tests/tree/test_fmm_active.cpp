// The cell-cell solver on active subsets: bitwise the forces of a full evaluation,
// inactive entries untouched, and degenerate input refused as by the tree.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "sim/fmm_solver.h"
#include "support/force_check.h"
#include "support/test_runtime.h"
#include "tree_bodies.h"
#include "units.h"

using namespace gcstream;
using Catch::Matchers::Contains;

TEST_CASE("fmm forces on active subsets equal those of a full evaluation bitwise", "[tree][fmm]") {
  auto rt = test::runtime();
  FmmSolver fmm(rt);
  const Particles p = test::king_in_subhalo(1000, 10000, 31);
  DeviceParticles dp(*rt, p);
  gcstream::cl::DeviceArray<cl_double4> acc(*rt, p.size(), "test accelerations");
  auto forces = [&](const ActiveSet& set) {
    acc.write(*rt, std::vector<cl_double4>(p.size(), cl_double4{{7, 7, 7, 7}}));
    fmm.compute(dp, set, {}, units::G, acc);
    return acc.read(*rt);
  };
  const auto full = forces(ActiveSet::everyone(*rt, p.size()));
  const TreeStats full_stats = fmm.last_stats();
  std::vector<std::uint32_t> gc(1000);
  for (std::uint32_t i = 0; i < 1000; ++i) gc[i] = i;
  // A scattered, unsorted list with a repeated entry.
  std::vector<std::uint32_t> scattered = test::sample_indices(p.size(), 300, 5);
  std::reverse(scattered.begin(), scattered.end());
  scattered.push_back(scattered[7]);
  for (const auto* list : {&gc, &scattered}) {
    const auto part = forces(ActiveSet::subset(*rt, *list));
    const TreeStats s = fmm.last_stats();
    std::vector<bool> active(p.size(), false);
    for (auto i : *list) active[i] = true;
    std::size_t differ = 0, touched = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (active[i]) differ += std::memcmp(&part[i], &full[i], sizeof(cl_double4)) != 0;
      else touched += part[i].s[0] != 7 || part[i].s[3] != 7;
    }
    std::printf("fmm    subset of %zu: %zu differ bitwise from the full evaluation, %zu inactive entries written, "
                "%zu targets computed\n",
                list->size(), differ, touched, s.targets);
    INFO("subset of " << list->size());
    CHECK(differ == 0);
    CHECK(touched == 0);
    // Only the active particles are computed (the work is a fraction of the full one).
    CHECK(s.targets == std::count(active.begin(), active.end(), true));
    CHECK(full_stats.targets == p.size());
  }
}

TEST_CASE("fmm refuses degenerate input and handles lone, massless and coincident particles", "[tree][fmm]") {
  auto rt = test::runtime();
  FmmSolver solver(rt);
  const Particles good = test::mixed_particles(500, 41);

  Particles one_point = good;
  for (auto& x : one_point.pos) x = Vec3{1, 2, 3};
  CHECK_THROWS_WITH(test::device_forces(solver, one_point, units::G), Contains("at one point"));
  Particles nan = good;
  nan.pos[17].y = std::nan("");
  CHECK_THROWS_WITH(test::device_forces(solver, nan, units::G), Contains("NaN or infinite"));
  Particles massless = good;
  for (auto& m : massless.mass) m = 0;
  CHECK_THROWS_WITH(test::device_forces(solver, massless, units::G), Contains("total mass"));
  CHECK_THROWS_WITH(FmmConfig{0.0}.resolved(rt->info()), Contains("theta"));
  FmmConfig bad_order;
  bad_order.order = 9;
  CHECK_THROWS_WITH(bad_order.resolved(rt->info()), Contains("order"));

  // N = 0 is a no-op; a lone particle feels nothing.
  Particles none;
  CHECK(test::device_forces(solver, none, units::G).empty());
  Particles lone;
  lone.push_back({0.1, 0.2, 0.3}, {}, 10.0, 0.0);
  const auto f = test::device_forces(solver, lone, units::G);
  CHECK(f[0].s[0] == 0.0);
  CHECK(f[0].s[3] == 0.0);

  // Usable after the refusals; massless tracers among massive particles.
  Particles tracers = test::mixed_particles(2000, 43);
  for (std::size_t i = 0; i < tracers.size(); i += 3) tracers.mass[i] = 0;
  const auto e = test::compare_with_reference(solver, tracers, units::G);
  std::printf("fmm    with massless tracers          %s\n", e.summary().c_str());
  CHECK(e.median_acc <= 2e-3);
  CHECK(e.p99_acc <= 1e-2);

  // Unsoftened coincident pairs (r = 0) contribute nothing, as on the host.
  Particles p = test::mixed_particles(2000, 47);
  for (std::size_t i = 0; i < 200; ++i) p.softening[i] = 0.0;
  for (std::size_t k = 0; k < 50; ++k) p.pos[2 * k + 1] = p.pos[2 * k];
  std::vector<std::uint32_t> sample(100);
  for (std::uint32_t i = 0; i < 100; ++i) sample[i] = i;
  const auto c = test::errors_on_sample(test::device_forces(solver, p, units::G), p, units::G, sample);
  std::printf("fmm    coincident point masses        %s\n", c.summary().c_str());
  CHECK(c.max_acc < 1e-2);
  CHECK(c.max_pot < 1e-3);
}
