// Forces on an active subset equal the same particles' forces from a full evaluation
// (for every solver), and entries of inactive particles are left alone.
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstring>
#include <memory>

#include "gravity/direct_solver.h"
#include "gravity/fmm_solver.h"
#include "gravity/tree_solver.h"
#include "support/force_check.h"
#include "support/test_runtime.h"
#include "tree_bodies.h"
#include "units.h"
#include "util/rng.h"

using namespace gcstream;

namespace {

// Forces with the buffer pre-filled by a sentinel, to see what is written.
std::vector<cl_double4> forces_over_sentinel(ForceSolver& solver, const Particles& p,
                                             const std::vector<std::uint32_t>& targets) {
  auto rt = test::runtime();
  DeviceParticles dp(*rt, p);
  gcstream::cl::DeviceArray<cl_double4> acc(*rt, p.size(), "test accelerations");
  acc.write(*rt, std::vector<cl_double4>(p.size(), cl_double4{{7, 7, 7, 7}}));
  solver.compute(dp, targets.empty() ? ActiveSet::everyone(*rt, p.size()) : ActiveSet::subset(*rt, targets), {},
                 units::G, acc);
  return acc.read(*rt);
}

// New positions written on the device as a drift kernel writes them (an upload is a new
// particle set to the solvers: DeviceParticles::upload_id).
void move_on_device(gcstream::cl::Runtime& rt, DeviceParticles& dp, const Particles& p) {
  std::vector<cl_double4> x(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) x[i] = cl_double4{{p.pos[i].x, p.pos[i].y, p.pos[i].z, 0.0}};
  dp.pos.write(rt, x);
}

}  // namespace

TEST_CASE("active-subset forces equal those of a full evaluation", "[tree][direct][fmm]") {
  auto rt = test::runtime();
  DirectSolver direct(rt);
  TreeSolver tree(rt);
  FmmSolver fmm(rt);
  const Particles p = test::king_in_subhalo(1000, 10000, 31);
  std::vector<std::uint32_t> gc = test::first_n(1000);
  // A scattered, unsorted list with a repeated entry.
  std::vector<std::uint32_t> scattered = test::sample_indices(p.size(), 300, 5);
  std::reverse(scattered.begin(), scattered.end());
  scattered.push_back(scattered[7]);
  for (ForceSolver* solver :
       {static_cast<ForceSolver*>(&direct), static_cast<ForceSolver*>(&tree), static_cast<ForceSolver*>(&fmm)}) {
    const auto full = forces_over_sentinel(*solver, p, {});
    for (const auto* list : {&gc, &scattered}) {
      const auto part = forces_over_sentinel(*solver, p, *list);
      std::vector<bool> active(p.size(), false);
      for (auto i : *list) active[i] = true;
      std::size_t differ = 0, touched = 0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (active[i]) differ += std::memcmp(&part[i], &full[i], sizeof(cl_double4)) != 0;
        else touched += part[i].s[0] != 7 || part[i].s[3] != 7;
      }
      std::printf("%-6s subset of %zu: %zu differ bitwise from the full evaluation, %zu inactive entries written\n",
                  solver->name().c_str(), list->size(), differ, touched);
      INFO(solver->name() << " subset of " << list->size());
      CHECK(differ == 0);
      CHECK(touched == 0);
    }
  }
}

TEST_CASE("a refitted tree keeps its accuracy after the particles drift", "[tree]") {
  auto rt = test::runtime();
  Particles p = test::king_in_subhalo(1000, 10000, 47);
  const std::vector<std::uint32_t> gc = test::first_n(1000);
  TreeSolver tree(rt);
  DeviceParticles dp(*rt, p);
  gcstream::cl::DeviceArray<cl_double4> acc(*rt, p.size(), "test accelerations");
  tree.compute(dp, ActiveSet::everyone(*rt, p.size()), {}, units::G, acc);
  const std::size_t nodes = tree.tree().n_nodes;
  // 20 Myr of straight-line drift (1 km/s ~ 1 pc/Myr): GC stars leave their cells and
  // subhalo particles move ~0.2 kpc, far more than between two rebuilds of a run.
  for (std::size_t i = 0; i < p.size(); ++i) p.pos[i] += 0.0204 * p.vel[i];
  move_on_device(*rt, dp, p);
  const ActiveSet subset = ActiveSet::subset(*rt, gc);
  tree.compute(dp, subset, {}, units::G, acc);
  CHECK(tree.tree().n_nodes == nodes);  // refitted, not rebuilt
  const auto e = test::errors_on_sample(acc.read(*rt), p, units::G, gc);
  TreeConfig rebuild;
  rebuild.refit_subsets = false;
  TreeSolver fresh(rt, rebuild);
  fresh.compute(dp, subset, {}, units::G, acc);
  const auto f = test::errors_on_sample(acc.read(*rt), p, units::G, gc);
  std::printf("tree   GC after a 20 Myr drift, refitted tree: %s; rebuilt: %s\n", e.summary().c_str(),
              f.summary().c_str());
  // The GC stars' errors are coherent (the subhalo's pull on the whole cluster, ~3e-3 at
  // the default theta in this small body): the refit must do as well as a rebuild.
  CHECK(e.median_acc <= 1.5 * f.median_acc);
  CHECK(e.p99_acc <= 1.5 * f.p99_acc);
  CHECK(e.max_acc <= 1.5 * f.max_acc);
}

TEST_CASE("a refitted tree that moved with its GC opens no more cells than a rebuilt one", "[tree]") {
  // Between two rebuilds of a run the GC and its subhalo move on together (200 km/s:
  // 100 pc in a 0.5 Myr substep), so every cell's centre of mass leaves the cell its keys
  // made. The opening radius must follow the particles: measured from the old cells, it
  // opened every cell near the GC, and each GC star summed the whole cluster directly.
  auto rt = test::runtime();
  Particles p = test::king_in_subhalo(8000, 20000, 53);
  const std::vector<std::uint32_t> gc = test::first_n(8000);
  std::vector<std::uint32_t> checked;
  for (std::uint32_t i = 0; i < 8000; i += 8) checked.push_back(i);
  TreeSolver tree(rt);
  DeviceParticles dp(*rt, p);
  gcstream::cl::DeviceArray<cl_double4> acc(*rt, p.size(), "test accelerations");
  tree.compute(dp, ActiveSet::everyone(*rt, p.size()), {}, units::G, acc);
  const Vec3 bulk{0.1, -0.05, 0.02};  // kpc
  for (std::size_t i = 0; i < p.size(); ++i) p.pos[i] += bulk + 0.0005 * p.vel[i];
  move_on_device(*rt, dp, p);
  const ActiveSet subset = ActiveSet::subset(*rt, gc);
  tree.compute(dp, subset, {}, units::G, acc);
  const TreeStats refit = tree.last_stats();
  const auto e = test::errors_on_sample(acc.read(*rt), p, units::G, checked);
  TreeConfig rebuild;
  rebuild.refit_subsets = false;
  TreeSolver fresh(rt, rebuild);
  fresh.compute(dp, subset, {}, units::G, acc);
  const TreeStats rebuilt = fresh.last_stats();
  const auto f = test::errors_on_sample(acc.read(*rt), p, units::G, checked);
  std::printf("tree   GC moved 0.11 kpc with its subhalo: refitted %.0f pairs + %.0f cells per star, %s; rebuilt %.0f + %.0f, %s\n",
              refit.particle_interactions, refit.cell_interactions, e.summary().c_str(), rebuilt.particle_interactions,
              rebuilt.cell_interactions, f.summary().c_str());
  CHECK(refit.interactions() <= 1.5 * rebuilt.interactions());
  CHECK(refit.particle_interactions <= 1.5 * rebuilt.particle_interactions);
  CHECK(e.median_acc <= 1.5 * f.median_acc);
  CHECK(e.p99_acc <= 1.5 * f.p99_acc);
}

TEST_CASE("a new upload to the same device particles is rebuilt, not refitted", "[tree][fmm]") {
  // A refit keeps the build's masses and softenings; an upload may change them (here
  // the softenings), so the next subset must see them as a fresh solver does.
  auto rt = test::runtime();
  Particles p = test::king_in_subhalo(500, 3000, 59);
  const std::vector<std::uint32_t> gc = test::first_n(500);
  TreeSolver tree(rt);
  FmmSolver fmm(rt);
  for (ForceSolver* s : {static_cast<ForceSolver*>(&tree), static_cast<ForceSolver*>(&fmm)}) {
    ForceSolver& solver = *s;
    INFO(solver.name());
    DeviceParticles dp(*rt, p);
    gcstream::cl::DeviceArray<cl_double4> acc(*rt, p.size(), "test accelerations");
    solver.compute(dp, ActiveSet::everyone(*rt, p.size()), {}, units::G, acc);
    Particles softer = p;
    for (auto& e : softer.softening) e *= 3;
    dp.upload(*rt, softer);
    const ActiveSet subset = ActiveSet::subset(*rt, gc);
    solver.compute(dp, subset, {}, units::G, acc);
    const auto got = acc.read(*rt);
    std::unique_ptr<ForceSolver> fresh;
    if (solver.name() == "tree") fresh = std::make_unique<TreeSolver>(rt);
    else fresh = std::make_unique<FmmSolver>(rt);
    DeviceParticles dq(*rt, softer);
    fresh->compute(dq, subset, {}, units::G, acc);
    CHECK(test::bitwise_differences(got, acc.read(*rt), gc) == 0);
  }
}
