// The tree's relative opening criterion (Gravity:opening relative): the first
// evaluation is the geometric one, later ones use each particle's previous |a|, the
// error falls with alpha, and a subset or a restored state reproduces a full
// evaluation bitwise.
#include <catch2/catch.hpp>
#include <cstdio>

#include "gravity/tree_solver.h"
#include "io/checkpoint.h"
#include "support/force_check.h"
#include "support/test_runtime.h"
#include "tree_bodies.h"
#include "units.h"

using namespace gcstream;

namespace {

TreeConfig relative_config(double theta, double alpha) {
  TreeConfig c;
  c.theta = theta;
  c.opening = "relative";
  c.alpha = alpha;
  return c;
}

// Evaluations of one particle set on the device, as a run makes them.
struct Evaluations {
  std::shared_ptr<gcstream::cl::Runtime> rt = test::runtime();
  const Particles& p;
  DeviceParticles dp;
  gcstream::cl::DeviceArray<cl_double4> acc;
  explicit Evaluations(const Particles& body) : p(body), dp(*rt, body), acc(*rt, body.size(), "test accelerations") {}

  // Forces of `targets` (all when empty) over a sentinel, read back.
  std::vector<cl_double4> operator()(ForceSolver& solver, const std::vector<std::uint32_t>& targets = {}) {
    acc.write(*rt, std::vector<cl_double4>(p.size(), cl_double4{{7, 7, 7, 7}}));
    solver.compute(dp, targets.empty() ? ActiveSet::everyone(*rt, p.size()) : ActiveSet::subset(*rt, targets), {},
                   units::G, acc);
    return acc.read(*rt);
  }
};

}  // namespace

TEST_CASE("relative opening starts geometric, then its error falls with alpha", "[tree][relative]") {
  const Particles p = test::king_in_subhalo(2000, 20000, 21);
  const auto sample = test::sample_indices(p.size(), 1500, 3);
  const auto everyone = test::first_n(p.size());
  Evaluations eval(p);
  TreeConfig geometric;
  geometric.theta = 0.9;
  TreeSolver geo(eval.rt, geometric);
  const auto g = eval(geo);
  const auto ge = test::errors_on_sample(g, p, units::G, sample);
  const double g_interactions = geo.last_stats().interactions();
  std::printf("tree theta=0.9 geometric: %s; %.0f interactions per particle\n", ge.summary().c_str(), g_interactions);

  // A tolerance that never binds gives the geometric forces, bitwise.
  {
    TreeSolver loose(eval.rt, relative_config(0.9, 1e6));
    eval(loose);
    CHECK(test::bitwise_differences(eval(loose), g, everyone) == 0);
  }
  double last_median = INFINITY, last_p99 = INFINITY, last_interactions = 0;
  for (double alpha : {0.02, 0.01, 0.005, 0.0025, 0.00125}) {
    TreeSolver rel(eval.rt, relative_config(0.9, alpha));
    // Without a previous acceleration the walk is the geometric one.
    CHECK(test::bitwise_differences(eval(rel), g, everyone) == 0);
    const auto e = test::errors_on_sample(eval(rel), p, units::G, sample);
    const double interactions = rel.last_stats().interactions();
    std::printf("tree theta=0.9 relative alpha=%.5f: %s; %.0f interactions per particle\n", alpha, e.summary().c_str(),
                interactions);
    INFO("alpha " << alpha << ": " << e.summary());
    CHECK(e.median_acc < last_median);
    CHECK(e.p99_acc < last_p99);
    CHECK(e.median_acc < ge.median_acc);
    CHECK(interactions > last_interactions);
    last_median = e.median_acc;
    last_p99 = e.p99_acc;
    last_interactions = interactions;
  }
  // GADGET's default tolerance on this body: well inside the geometric errors.
  CHECK(last_median < 0.5 * ge.median_acc);
}

TEST_CASE("relative opening: subsets and restored states reproduce a full evaluation bitwise", "[tree][relative]") {
  const Particles p = test::king_in_subhalo(1000, 10000, 31);
  Evaluations eval(p);
  const TreeConfig c = relative_config(0.9, 0.005);
  TreeSolver tree(eval.rt, c);
  const auto first = eval(tree);
  const auto full = eval(tree);  // with the first evaluation's |a|
  REQUIRE(test::bitwise_differences(first, full, test::first_n(p.size())) > 0);
  // A checkpoint taken now holds the state the last full evaluation read.
  io::Checkpoint cp;
  tree.dump(cp);
  REQUIRE(cp.per_particle_floats.count("TreeOpenAcc"));
  REQUIRE(cp.floats("TreeOpenAcc").size() == p.size());

  std::vector<std::uint32_t> scattered = test::sample_indices(p.size(), 300, 5);
  std::reverse(scattered.begin(), scattered.end());
  for (const auto& list : {test::first_n(1000), scattered}) {
    tree.restore(cp);
    const auto part = eval(tree, list);
    std::vector<bool> active(p.size(), false);
    for (auto i : list) active[i] = true;
    std::size_t touched = 0;
    for (std::size_t i = 0; i < p.size(); ++i) touched += !active[i] && (part[i].s[0] != 7 || part[i].s[3] != 7);
    const std::size_t differ = test::bitwise_differences(part, full, list);
    std::printf("tree relative subset of %zu: %zu differ bitwise from the full evaluation, %zu inactive written\n",
                list.size(), differ, touched);
    CHECK(differ == 0);
    CHECK(touched == 0);
  }
  // A new solver (a restarted run) restored from the checkpoint.
  TreeSolver restarted(eval.rt, c);
  restarted.restore(cp);
  CHECK(test::bitwise_differences(eval(restarted), full, test::first_n(p.size())) == 0);
  // A geometric solver neither writes nor reads the state.
  TreeSolver geo(eval.rt);
  io::Checkpoint none;
  geo.dump(none);
  CHECK(none.per_particle_floats.empty());
}

TEST_CASE("relative opening refuses impossible settings in one line", "[tree][relative]") {
  auto rt = test::runtime();
  TreeConfig c = relative_config(0.9, 0.0);
  CHECK_THROWS_WITH(TreeSolver(rt, c), Catch::Contains("alpha"));
  c.alpha = 0.005;
  c.opening = "gadget";
  CHECK_THROWS_WITH(TreeSolver(rt, c), Catch::Contains("geometric or relative"));
}
