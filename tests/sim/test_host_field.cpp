// The host galaxy on the device: table + disk kernel against the double host model,
// and an orbit integrated with the N-body kernels in that field alone.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "ic/rng.h"
#include "potential/device_table.h"
#include "sim/block_step.h"
#include "sim/direct_solver.h"
#include "sim/fixed_step.h"
#include "sim/host_field.h"
#include "support/test_runtime.h"

using namespace gcstream;
namespace gcl = gcstream::cl;

namespace {
const potential::GalPot& milky_way() {
  static const potential::GalPot mw(potential::db98_model1());
  return mw;
}
}  // namespace

TEST_CASE("device host field agrees with the host GalPot to < 1e-5 in acceleration (0.1-200 kpc)", "[sim][host_field]") {
  auto rt = test::runtime();
  const auto& mw = milky_way();
  DeviceHostField field(rt, potential::FieldTable::from_galpot(mw));
  const std::size_t n = 20000;
  Particles p;
  Rng rng(77);
  for (std::size_t i = 0; i < n; ++i) {
    // log-uniform radius, isotropic direction, with a tenth of the points within 0.3 kpc of the plane
    const double r = 0.1 * std::pow(2000.0, rng.uniform());
    const double cz = i % 10 == 0 ? (0.3 / r) * (2 * rng.uniform() - 1) : 2 * rng.uniform() - 1;
    const double sz = std::sqrt(std::max(0.0, 1 - cz * cz)), ph = 2 * M_PI * rng.uniform();
    p.push_back({r * sz * std::cos(ph), r * sz * std::sin(ph), r * cz}, {}, 1.0, 0.01);
  }
  DeviceParticles dp(*rt, p);
  gcl::DeviceArray<cl_double4> ext(*rt, n, "ext");
  field.evaluate(dp, ActiveSet::everyone(*rt, n), ext);
  const auto got = ext.read(*rt);
  double worst_acc = 0, worst_phi = 0, worst_r = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 a;
    const double phi = mw.eval(p.pos[i], &a);
    const double err = norm(Vec3{got[i].s[0], got[i].s[1], got[i].s[2]} - a) / norm(a);
    if (err > worst_acc) worst_acc = err, worst_r = norm(p.pos[i]);
    worst_phi = std::max(worst_phi, std::fabs(got[i].s[3] / phi - 1));
  }
  std::printf("host field device vs host, %zu points 0.1-200 kpc: max rel err |a| %.2e (at r = %.2f kpc), Phi %.2e\n", n,
              worst_acc, worst_r, worst_phi);
  CHECK(worst_acc < 1e-5);
  CHECK(worst_phi < 1e-6);

  // An index list evaluates only the listed particles.
  gcl::DeviceArray<cl_double4> ext2(*rt, n, "ext2");
  ext2.write(*rt, std::vector<cl_double4>(n, cl_double4{{0, 0, 0, 0}}));
  field.evaluate(dp, ActiveSet::subset(*rt, {5, 17}), ext2);
  const auto sub = ext2.read(*rt);
  CHECK(sub[5].s[3] == got[5].s[3]);
  CHECK(sub[17].s[0] == got[17].s[0]);
  CHECK(sub[6].s[3] == 0.0);
}

TEST_CASE("a circular orbit at 60 kpc in the device host field keeps its radius to 0.1% over 8 Gyr", "[sim][host_field]") {
  auto rt = test::runtime();
  const auto& mw = milky_way();
  DeviceHostField field(rt, potential::FieldTable::from_galpot(mw));
  // In the disk plane, where an axisymmetric (flattened) host has circular orbits.
  const double R = 60;
  const Vec3 x{R / std::sqrt(2.0), R / std::sqrt(2.0), 0};
  const double v = mw.circular_speed(R);
  Particles p;
  p.push_back(x, {-v / std::sqrt(2.0), v / std::sqrt(2.0), 0}, 1.0, 0.0);
  DeviceParticles dp(*rt, p);
  DirectSolver solver(rt);
  FixedStepIntegrator integ(rt, solver, dp, units::G, x, &field);
  const double t_end = 8.0 / units::time_unit_gyr;
  const double dt = 1.0 / units::time_unit_myr;  // 1 Myr
  const long steps = std::lround(t_end / dt);
  double r_min = R, r_max = R;
  const int chunks = 400;
  for (int c = 0; c < chunks; ++c) {
    integ.advance(steps / chunks, dt);
    dp.download(*rt, p);
    const double r = norm(p.pos[0]);
    r_min = std::min(r_min, r);
    r_max = std::max(r_max, r);
  }
  std::printf("60 kpc orbit in the device host field, 8 Gyr at 1 Myr steps: r from %.4f to %.4f kpc "
              "(max deviation %.3f%%), v_c = %.2f km/s\n",
              r_min, r_max, 100 * std::max(R - r_min, r_max - R) / R, v);
  CHECK(r_max / R - 1 < 1e-3);
  CHECK(1 - r_min / R < 1e-3);
}

TEST_CASE("block steps resolve an orbit plunging through the Galactic centre (host-orbit criterion)", "[sim][host_field]") {
  auto rt = test::runtime();
  DeviceHostField field(rt, potential::FieldTable::from_galpot(milky_way()));
  // Debris-like: from 30 kpc nearly radially in, through the bulge at a few hundred km/s.
  Particles p;
  p.push_back({30, 0, 0.3}, {0, 8, 0}, 1.0, 0.02);
  DirectSolver solver(rt);
  auto worst_energy_error = [&](bool host_orbit_criterion, std::size_t& finest) {
    DeviceParticles dp(*rt, p);
    BlockStepConfig cfg;
    cfg.dt_max = 1.0 / units::time_unit_myr;
    cfg.max_level = 8;
    cfg.eta = 0.2;
    cfg.host_orbit_criterion = host_orbit_criterion;
    BlockStepIntegrator integ(rt, solver, dp, units::G, cfg, &field);
    auto energy = [&] {
      Particles q = p;
      dp.download(*rt, q);
      const auto ext = integ.external_acc().read(*rt);
      return 0.5 * dot(q.vel[0], q.vel[0]) + ext[0].s[3];
    };
    integ.prepare();
    const double e0 = energy();
    double worst = 0;
    finest = 0;
    for (int k = 0; k < 1000; ++k) {  // 1 Gyr, several radial periods
      integ.advance(1);
      worst = std::max(worst, std::fabs(energy() / e0 - 1));
      finest = std::max<std::size_t>(finest, integ.levels()[0]);
    }
    return worst;
  };
  std::size_t level_on = 0, level_off = 0;
  const double on = worst_energy_error(true, level_on), off = worst_energy_error(false, level_off);
  std::printf("plunging orbit, 1 Gyr, dt_max = 1 Myr: max |dE/E| %.2e with the host-orbit criterion (finest level %zu), "
              "%.2e without (level %zu)\n", on, level_on, off, level_off);
  // eta = 0.2 puts ~40 steps into the passage (8.7e-4); without the term the particle
  // crosses the bulge in one or two 1 Myr steps (2e-2).
  CHECK(on < 2e-3);
  CHECK(on < 0.1 * off);
}
