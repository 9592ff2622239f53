// The host galaxy on the device: table + disk kernel against the double host model,
// and an orbit integrated with the N-body kernels in that field alone.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "ic/king.h"
#include "potential/device_table.h"
#include "integrate/block_step.h"
#include "gravity/direct_solver.h"
#include "integrate/fixed_step.h"
#include "external/host_field.h"
#include "support/test_runtime.h"
#include "util/rng.h"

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

TEST_CASE("block steps on several levels with the host field keep a GC's energy on an eccentric orbit (N > 1)",
          "[sim][host_field][block_step]") {
  auto rt = test::runtime();
  DeviceHostField field(rt, potential::FieldTable::from_galpot(milky_way()));
  // A 500-star King GC (1e4 Msun, 2 pc softening) from 20 kpc on an orbit whose
  // pericentre (~2 kpc) takes it through the bulge: the host-orbit terms and the GC's
  // own forces both put stars on fine levels.
  ic::KingParams k;
  k.mass = 1e4;
  k.particle_mass = 20;
  Particles p = ic::sample(ic::KingModel(k), 9, 0);
  for (std::size_t i = 0; i < p.size(); ++i) p.pos[i] += Vec3{20, 0, 0.5}, p.vel[i] += Vec3{0, 40, 0};
  DirectSolver solver(rt);
  const double dt_max = 1.0 / units::time_unit_myr;
  const long steps = 300;  // 0.3 Gyr: infall, pericentre, the way out
  auto energy = [&](const DeviceParticles& dp, const gcl::DeviceArray<cl_double4>& self,
                    const gcl::DeviceArray<cl_double4>& ext) {
    Particles q = p;
    dp.download(*rt, q);
    const auto a = self.read(*rt), e = ext.read(*rt);
    double sum = 0;
    for (std::size_t i = 0; i < q.size(); ++i)
      sum += q.mass[i] * (0.5 * dot(q.vel[i], q.vel[i]) + 0.5 * a[i].s[3] + e[i].s[3]);
    return sum;
  };

  DeviceParticles dp(*rt, p);
  BlockStepConfig cfg;
  cfg.dt_max = dt_max;
  cfg.max_level = 6;
  cfg.eta = 0.05;
  BlockStepIntegrator block(rt, solver, dp, units::G, cfg, &field);
  block.prepare();
  const double e0 = energy(dp, block.acc_pot(), block.external_acc());
  double worst_block = 0, r_min = 1e9;
  unsigned finest = 0, coarsest = 6;
  Particles now = p;
  for (long s = 0; s < steps; s += 10) {
    block.advance(10);
    dp.download(*rt, now);
    r_min = std::min(r_min, norm(now.pos[0]));
    worst_block = std::max(worst_block, std::fabs(energy(dp, block.acc_pot(), block.external_acc()) / e0 - 1));
    for (auto l : block.levels()) finest = std::max<unsigned>(finest, l), coarsest = std::min<unsigned>(coarsest, l);
  }
  // The same with every star on dt_max / 8.
  DeviceParticles fp(*rt, p);
  FixedStepIntegrator fixed(rt, solver, fp, units::G, {}, &field);
  fixed.compute_forces();
  const double f0 = energy(fp, fixed.acc_pot(), fixed.external_acc());
  double worst_fixed = 0;
  for (long s = 0; s < steps; s += 10) {
    fixed.advance(10 * 8, dt_max / 8);
    fixed.compute_forces();
    worst_fixed = std::max(worst_fixed, std::fabs(energy(fp, fixed.acc_pot(), fixed.external_acc()) / f0 - 1));
  }
  std::printf("GC of %zu stars on an eccentric orbit, 0.3 Gyr, closest sampled approach %.1f kpc: block steps (levels %u-%u seen at sync points) max |dE/E| "
              "%.2e with %.3g force evaluations; fixed dt_max/8: %.2e with %.3g\n",
              p.size(), r_min, coarsest, finest, worst_block, static_cast<double>(block.particle_force_evaluations()),
              worst_fixed, 8.0 * steps * p.size());
  CHECK(r_min < 5);
  CHECK(finest > coarsest);  // several levels
  CHECK(worst_block < 3 * worst_fixed);
}
