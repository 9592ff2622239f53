// The direct-summation kernels against the double-precision host reference.
#include <catch2/catch.hpp>
#include <cstdio>
#include <numeric>

#include "gravity/direct_reference.h"
#include "gravity/direct_solver.h"
#include "particles/device_particles.h"
#include "support/force_check.h"
#include "support/test_runtime.h"
#include "units.h"
#include "util/rng.h"

using namespace gcstream;
namespace gcl = gcstream::cl;

namespace {

std::vector<DirectKernelConfig> variants() {
  using V = DirectKernelConfig::Variant;
  DirectKernelConfig a;  // the device default (vector + x86 estimate on PoCL)
  DirectKernelConfig b;
  b.variant = V::vector;
  b.vector_width = 8;
  b.rsqrt = "rsqrt";
  DirectKernelConfig c;
  c.variant = V::vector;
  c.vector_width = 4;
  c.rsqrt = "rsqrt";
  c.block = 7;  // many float blocks, to exercise the double accumulation
  DirectKernelConfig d;
  d.variant = V::tiled;
  d.work_group_size = 64;
  return {a, b, c, d};
}

// Every k-th particle in a shuffled order: a non-trivial active list.
std::vector<std::uint32_t> some_targets(std::size_t n, std::uint64_t seed) {
  std::vector<std::uint32_t> t(n);
  std::iota(t.begin(), t.end(), 0u);
  Rng rng(seed);
  for (std::size_t i = n; i > 1; --i) std::swap(t[i - 1], t[rng.next_u64() % i]);
  t.resize(std::max<std::size_t>(1, n / 3));
  return t;
}

}  // namespace

TEST_CASE("direct kernels match the double-precision host sum (acc < 1e-4, pot < 1e-5 relative)", "[kernels][direct]") {
  auto rt = test::runtime();
  for (const auto& config : variants()) {
    DirectSolver solver(rt, config);
    for (std::size_t n : {1, 2, 7, 100, 1000, 4099}) {
      const Particles p = test::mixed_particles(n, 100 + n);
      for (bool subset : {false, true}) {
        const auto targets = subset ? some_targets(n, n) : std::vector<std::uint32_t>{};
        const auto e = test::compare_with_reference(solver, p, units::G, targets);
        std::printf("direct %-32s N=%-5zu %-7s %s\n", solver.config().describe().c_str(), n,
                    subset ? "subset" : "all", e.summary().c_str());
        INFO(solver.config().describe() << " N=" << n << (subset ? " subset " : " all ") << e.summary());
        CHECK(e.max_acc < 1e-4);
        CHECK(e.max_pot < 1e-5);
      }
    }
  }
}

TEST_CASE("direct potentials alone are bitwise the potentials of a full evaluation", "[kernels][direct]") {
  // The diagnostics' unbinding needs potentials only (compute_potentials: the vector
  // variant's GC_POTENTIAL_ONLY build, the tiled one's full kernel).
  auto rt = test::runtime();
  for (const auto& config : variants()) {
    DirectSolver solver(rt, config);
    for (std::size_t n : {1, 7, 1000, 4099}) {
      const Particles p = test::mixed_particles(n, 300 + n);
      DeviceParticles dp(*rt, p);
      for (bool subset : {false, true}) {
        const auto targets = subset ? some_targets(n, n + 1) : std::vector<std::uint32_t>{};
        const ActiveSet active = subset ? ActiveSet::subset(*rt, targets) : ActiveSet::everyone(*rt, n);
        gcl::DeviceArray<cl_double4> full(*rt, n, "test forces"), pot(*rt, n, "test potentials");
        const std::vector<cl_double4> zero(n, cl_double4{{0, 0, 0, 0}});
        full.write(*rt, zero);
        pot.write(*rt, zero);
        solver.compute(dp, active, Vec3{0.1, 0, 0}, units::G, full);
        solver.compute_potentials(dp, active, Vec3{0.1, 0, 0}, units::G, pot);
        const auto a = full.read(*rt), b = pot.read(*rt);
        std::size_t differ = 0, nonzero = 0;
        for (std::size_t i = 0; i < n; ++i) {
          differ += a[i].s[3] != b[i].s[3];
          nonzero += b[i].s[3] != 0;
        }
        INFO(solver.config().describe() << " N=" << n << (subset ? " subset" : " all"));
        CHECK(differ == 0);
        CHECK(nonzero == (n == 1 ? 0 : subset ? targets.size() : n));
      }
    }
  }
}

TEST_CASE("direct kernels conserve momentum: sum m a = 0 to float precision", "[kernels][direct]") {
  auto rt = test::runtime();
  for (const auto& config : variants()) {
    DirectSolver solver(rt, config);
    const Particles p = test::mixed_particles(4099, 7);
    const auto f = test::device_forces(solver, p, units::G);
    Vec3 net;
    double scale = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3 a{f[i].s[0], f[i].s[1], f[i].s[2]};
      net += p.mass[i] * a;
      scale += p.mass[i] * norm(a);
    }
    std::printf("direct %-32s |sum m a| / sum m|a| = %.2e\n", solver.config().describe().c_str(), norm(net) / scale);
    INFO(solver.config().describe());
    CHECK(norm(net) / scale < 1e-6);
  }
}

TEST_CASE("direct kernels handle zero softening, coincident particles and a lone particle", "[kernels][direct]") {
  auto rt = test::runtime();
  for (const auto& config : variants()) {
    DirectSolver solver(rt, config);
    INFO(solver.config().describe());
    Particles lone;
    lone.push_back({0.1, 0.2, 0.3}, {}, 10.0, 0.0);
    const auto f1 = test::device_forces(solver, lone, units::G);
    CHECK(f1[0].s[0] == 0.0);
    CHECK(f1[0].s[3] == 0.0);

    // Point masses (zero softening), plus two softened particles at the same place.
    Particles p = test::mixed_particles(37, 3);
    for (std::size_t i = 0; i < 5; ++i) p.softening[i] = 0.0;
    p.pos[6] = p.pos[5];
    const auto e = test::compare_with_reference(solver, p, units::G);
    INFO(e.summary());
    CHECK(e.max_acc < 1e-4);
    CHECK(e.max_pot < 1e-5);
  }
}

TEST_CASE("direct kernels: coincident point masses (zero softening, r = 0) contribute nothing, as on the host",
          "[kernels][direct]") {
  // Snapshots from other codes can hold zero softening; two particles at one place then
  // have r = 0, where 1/sqrt(0) * 0 is NaN unless the kernel skips the pair.
  auto rt = test::runtime();
  Particles p = test::mixed_particles(41, 5);
  for (std::size_t i = 0; i < 8; ++i) p.softening[i] = 0.0;
  p.pos[1] = p.pos[0];                      // a coincident unsoftened pair
  p.pos[3] = p.pos[4] = p.pos[2];           // and a triple
  p.pos[20] = p.pos[5];                     // unsoftened on softened: r^2 = e^2 > 0
  for (const auto& config : variants()) {
    DirectSolver solver(rt, config);
    for (bool subset : {false, true}) {
      const auto targets = subset ? std::vector<std::uint32_t>{4, 0, 20, 1, 9} : std::vector<std::uint32_t>{};
      const auto e = test::compare_with_reference(solver, p, units::G, targets);
      INFO(solver.config().describe() << (subset ? " subset " : " all ") << e.summary());
      CHECK(e.max_acc < 1e-4);
      CHECK(e.max_pot < 1e-5);
    }
  }
}

TEST_CASE("direct forces are independent of the reference point up to float rounding", "[kernels][direct]") {
  // Positions 60 kpc from the origin, a GC-sized clump: float32 on absolute positions
  // would lose the 2 pc scale; relative to a nearby reference it does not.
  auto rt = test::runtime();
  DirectSolver solver(rt);
  Particles p = test::mixed_particles(500, 11);
  for (auto& x : p.pos) x = 0.05 * x + Vec3{60.0, 0.0, 0.0};
  DeviceParticles dp(*rt, p);
  gcl::DeviceArray<cl_double4> acc(*rt, p.size(), "acc");
  solver.compute(dp, ActiveSet::everyone(*rt, p.size()), Vec3{60.0, 0.0, 0.0}, units::G, acc);
  const auto got = acc.read(*rt);
  const auto ref = direct_sum_reference(p, units::G);
  double worst = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    worst = std::max(worst, norm(Vec3{got[i].s[0], got[i].s[1], got[i].s[2]} - ref.acc[i]) / norm(ref.acc[i]));
  std::printf("direct at 60 kpc with a local reference point: max acc rel err %.2e\n", worst);
  CHECK(worst < 1e-4);
}
