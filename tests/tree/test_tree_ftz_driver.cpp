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
#include <vector>

#include "sim/direct_solver.h"
#include "sim/tree_solver.h"
#include "support/ftz_driver.h"
#include "support/test_runtime.h"
#include "tree_bodies.h"
#include "units.h"

using namespace gcstream;

namespace {

// The largest |a - b| / |b| over particles (acceleration) and |Phi - Phi_b| / |Phi_b|.
double max_relative_change(const std::vector<cl_double4>& a, const std::vector<cl_double4>& b) {
  double worst = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Vec3 u{a[i].s[0], a[i].s[1], a[i].s[2]}, v{b[i].s[0], b[i].s[1], b[i].s[2]};
    const double da = norm(u - v) / std::max(norm(v), 1e-300), dp = std::fabs(a[i].s[3] - b[i].s[3]) / std::max(std::fabs(b[i].s[3]), 1e-300);
    worst = std::max({worst, std::isfinite(da) ? da : INFINITY, std::isfinite(dp) ? dp : INFINITY});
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
  auto rt = test::runtime();
  TreeConfig gpu_shapes;  // the GPU walk shapes (vector width 8, groups of 64) on any device
  gpu_shapes.vector_width = 8;
  gpu_shapes.walk_group = 64;
  const std::vector<Solver> solvers{
      {"direct", [&] { return std::make_unique<DirectSolver>(rt); }},
      {"tree", [&] { return std::make_unique<TreeSolver>(rt); }},
      {"tree (GPU shapes)", [&] { return std::make_unique<TreeSolver>(rt, gpu_shapes); }},
  };
  const Particles p = test::king_in_subhalo(1000, 5000, 21);
  const auto subset = test::sample_indices(p.size(), 700, 5);
  for (const auto& s : solvers) {
    for (const auto* targets : {static_cast<const std::vector<std::uint32_t>*>(nullptr), &subset}) {
      auto solver = s.make();
      const auto plain = test::device_forces(*solver, p, units::G, targets ? *targets : std::vector<std::uint32_t>{});
      test::FtzDriverReport report;
      std::vector<cl_double4> flushed;
      {
        auto fresh = s.make();  // built and walked wholly under the emulation
        test::FtzDriverEmulation ftz;
        flushed = test::device_forces(*fresh, p, units::G, targets ? *targets : std::vector<std::uint32_t>{});
        report = ftz.report();
      }
      const double change = max_relative_change(flushed, plain);
      std::printf("%-18s %-8s largest force change under FTZ %.2e (%s)\n", s.name, targets ? "subset" : "all",
                  change, report.summary().c_str());
      INFO(s.name << (targets ? " subset" : " all") << ": " << report.summary());
      REQUIRE(report.launches > 0);       // the emulation saw the solver's kernels
      REQUIRE(report.float_arguments > 0);
      REQUIRE(report.kernels_without_info == 0);
      CHECK(change <= 1e-6);
    }
  }
}
