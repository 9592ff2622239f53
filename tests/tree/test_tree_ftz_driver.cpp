// Portability: the force solvers' kernels must not carry integers (or anything else)
// as float bit patterns, which a GPU driver that flushes denormals or canonicalises
// NaNs would change (issue 11, defect 5). Every float-typed kernel argument is passed
// through such a driver's rewrite (support/ftz_driver.h) and the forces must not move.
// Add new solvers (and launch shapes) to the list.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gravity/direct_solver.h"
#include "gravity/tree_solver.h"
#include "support/ftz_driver.h"
#include "support/scoped_env.h"
#include "support/test_runtime.h"
#include "tree_bodies.h"
#include "units.h"

using namespace gcstream;

namespace {

// The largest relative change of a particle's acceleration (|a - b| / |b|) or potential;
// a NaN counts as infinite.
double max_relative_change(const std::vector<cl_double4>& a, const std::vector<cl_double4>& b) {
  auto relative = [](double d, double scale) {
    const double r = d / std::max(scale, 1e-300);
    return std::isfinite(r) ? r : INFINITY;
  };
  double worst = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Vec3 u{a[i].s[0], a[i].s[1], a[i].s[2]}, v{b[i].s[0], b[i].s[1], b[i].s[2]};
    const double d_pot = std::fabs(a[i].s[3] - b[i].s[3]);
    worst = std::max({worst, relative(norm(u - v), norm(v)), relative(d_pot, std::fabs(b[i].s[3]))});
  }
  return worst;
}

struct Solver {
  const char* name;
  std::function<std::unique_ptr<ForceSolver>()> make;
};

}  // namespace

TEST_CASE("force solvers give the same forces on a driver that flushes denormal floats and canonicalises NaNs",
          "[tree][direct][ftz]") {
  // The GPU variants too (the CI pass under GCSTREAM_KERNEL_PROFILE=gpu runs this test
  // with every kernel in its GPU shape). Every program is compiled from source in a
  // runtime of its own: Intel's runtime keeps no argument types in a program loaded
  // from a cached binary, and the emulation finds float arguments by their types.
  test::ScopedEnv no_cached_binaries("GCSTREAM_CACHE_DIR", "off");
  auto rt = std::make_shared<gcstream::cl::Runtime>(test::runtime()->info());
  DirectKernelConfig tiled;
  tiled.variant = DirectKernelConfig::Variant::tiled;
  TreeConfig gpu_walk;
  gpu_walk.vector_width = 8;
  gpu_walk.walk_group = 64;
  const std::vector<Solver> solvers{
      {"direct", [&] { return std::make_unique<DirectSolver>(rt); }},
      {"direct (tiled)", [&] { return std::make_unique<DirectSolver>(rt, tiled); }},
      {"tree", [&] { return std::make_unique<TreeSolver>(rt); }},
      {"tree (GPU walk)", [&] { return std::make_unique<TreeSolver>(rt, gpu_walk); }},
  };
  const Particles p = test::king_in_subhalo(1000, 5000, 21);
  const std::vector<std::vector<std::uint32_t>> target_sets{{}, test::sample_indices(p.size(), 700, 5)};
  for (const auto& s : solvers) {
    for (const auto& targets : target_sets) {
      const char* which = targets.empty() ? "all" : "subset";
      auto plain_solver = s.make();
      const auto plain = test::device_forces(*rt, *plain_solver, p, units::G, targets);
      auto solver = s.make();  // a fresh one: nothing carried over from the plain run
      test::FtzDriverReport report;
      std::vector<cl_double4> flushed;
      {
        test::FtzDriverEmulation ftz;
        flushed = test::device_forces(*rt, *solver, p, units::G, targets);
        report = ftz.report();
      }
      const double change = max_relative_change(flushed, plain);
      std::printf("%-16s %-6s largest force change under FTZ %.2e (%s)\n", s.name, which, change,
                  report.summary().c_str());
      INFO(s.name << " " << which << ": " << report.summary());
      REQUIRE(report.launches > 0);  // the emulation saw the solver's kernels and their float arguments
      REQUIRE(report.float_arguments > 0);
      REQUIRE(report.kernels_without_info == 0);
      CHECK(change <= 1e-6);
    }
  }
}
