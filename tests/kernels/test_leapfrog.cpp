// Kick and drift kernels against the same updates done on the host in double.
#include <catch2/catch.hpp>

#include "integrate/leapfrog.h"
#include "support/test_runtime.h"
#include "util/rng.h"

using namespace gcstream;
namespace gcl = gcstream::cl;

namespace {

Particles random_state(std::size_t n) {
  Particles p;
  Rng rng(5);
  for (std::size_t i = 0; i < n; ++i)
    p.push_back({rng.uniform() * 60, rng.uniform(), -rng.uniform()}, {rng.uniform() * 200, -rng.uniform(), 1.0}, 1.0,
                0.002);
  return p;
}

std::vector<cl_double4> random_field(std::size_t n, std::uint64_t seed) {
  std::vector<cl_double4> a(n);
  Rng rng(seed);
  for (auto& v : a) v = cl_double4{{rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5, 1e6}};
  return a;
}

}  // namespace

TEST_CASE("kick adds dt * (a + a_ext) in double, for all particles or an index list", "[kernels][leapfrog]") {
  auto rt = test::runtime();
  Leapfrog lf(rt);
  const std::size_t n = 1001;
  const Particles p0 = random_state(n);
  const auto acc = random_field(n, 1), ext = random_field(n, 2);
  gcl::DeviceArray<cl_double4> dacc(*rt, n, "acc"), dext(*rt, n, "ext");
  dacc.write(*rt, acc);
  dext.write(*rt, ext);
  const double dt = 0.37;

  for (bool subset : {false, true}) {
    for (bool with_ext : {false, true}) {
      DeviceParticles dp(*rt, p0);
      std::vector<std::uint32_t> idx;
      for (std::uint32_t i = 0; i < n; i += 3) idx.push_back(i);
      const ActiveSet active = subset ? ActiveSet::subset(*rt, idx) : ActiveSet::everyone(*rt, n);
      lf.kick(dp, active, dacc, dt, with_ext ? &dext : nullptr);
      Particles p = p0;
      dp.download(*rt, p);
      INFO("subset " << subset << " ext " << with_ext);
      for (std::size_t i = 0; i < n; ++i) {
        const bool moved = !subset || i % 3 == 0;
        Vec3 expect = p0.vel[i];
        if (moved) {
          expect += dt * Vec3{acc[i].s[0], acc[i].s[1], acc[i].s[2]};
          if (with_ext) expect += dt * Vec3{ext[i].s[0], ext[i].s[1], ext[i].s[2]};
        }
        REQUIRE(norm(p.vel[i] - expect) <= 1e-14 * norm(expect));
        REQUIRE(norm(p.pos[i] - p0.pos[i]) == 0.0);
      }
    }
  }
}

TEST_CASE("drift adds dt * v in double precision, for all particles or an index list", "[kernels][leapfrog]") {
  auto rt = test::runtime();
  Leapfrog lf(rt);
  const std::size_t n = 777;
  const Particles p0 = random_state(n);
  for (bool subset : {false, true}) {
    DeviceParticles dp(*rt, p0);
    std::vector<std::uint32_t> idx = {776, 0, 5, 300};
    const ActiveSet active = subset ? ActiveSet::subset(*rt, idx) : ActiveSet::everyone(*rt, n);
    const double dt = 1e-4;
    lf.drift(dp, active, dt);
    Particles p = p0;
    dp.download(*rt, p);
    for (std::size_t i = 0; i < n; ++i) {
      const bool moved = !subset || i == 776 || i == 0 || i == 5 || i == 300;
      const Vec3 expect = moved ? p0.pos[i] + dt * p0.vel[i] : p0.pos[i];
      // A 60 kpc position moved by 0.02 kpc keeps its 1e-16 relative precision.
      REQUIRE(norm(p.pos[i] - expect) <= 1e-15 * norm(expect));
      REQUIRE(norm(p.vel[i] - p0.vel[i]) == 0.0);
    }
  }
}
