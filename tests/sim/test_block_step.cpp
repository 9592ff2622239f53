// Hierarchical block time steps against the fixed smallest step.
#include <catch2/catch.hpp>
#include <array>
#include <cmath>
#include <cstdio>

#include "analysis/energy.h"
#include "ic/king.h"
#include "integrate/block_step.h"
#include "gravity/direct_solver.h"
#include "integrate/fixed_step.h"
#include "support/test_runtime.h"
#include "units.h"

using namespace gcstream;

namespace {

double energy_from(gcstream::cl::Runtime& rt, const DeviceParticles& dp, const gcstream::cl::DeviceArray<cl_double4>& acc) {
  Particles p;
  p.resize(dp.n);
  p.mass = dp.mass.read(rt);
  dp.download(rt, p);
  const auto a = acc.read(rt);
  std::vector<double> phi(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) phi[i] = a[i].s[3];
  return analysis::energy_budget(p, phi).total();
}

}  // namespace

TEST_CASE("block steps on several levels conserve a King GC's energy as well as fixed steps, without drift",
          "[sim][block_step]") {
  auto rt = test::runtime();
  // The runs' GC (King W0 = 2.5, r_t = 0.1 kpc, 2 pc softening), 2500 stars of 20 Msun,
  // isolated, for 0.1 Gyr (1.4 crossing times of the outer parts, many of the core).
  ic::KingParams k;
  k.particle_mass = 20;
  const Particles p0 = ic::sample(ic::KingModel(k), 3, 0);
  BlockStepConfig cfg;
  cfg.dt_max = 0.5 / units::time_unit_myr;
  cfg.max_level = 6;
  cfg.eta = 0.03;  // small enough to spread the stars over several levels
  const long big_steps = 200, every = 20;
  DirectSolver solver(rt);

  DeviceParticles dp(*rt, p0);
  BlockStepIntegrator block(rt, solver, dp, units::G, cfg);
  block.prepare();
  const double e0 = energy_from(*rt, dp, block.acc_pot());
  double worst_block = 0, end_block = 0;
  std::array<std::size_t, 7> occupancy{};
  for (long s = 0; s < big_steps; s += every) {
    block.advance(every);
    end_block = energy_from(*rt, dp, block.acc_pot()) / e0 - 1;
    worst_block = std::max(worst_block, std::fabs(end_block));
    for (auto l : block.levels()) ++occupancy[l];
  }
  std::size_t finest = 0, deep = 0;
  for (std::size_t l = 0; l < occupancy.size(); ++l)
    if (occupancy[l] > 0) finest = l;
  for (std::size_t l = 2; l < occupancy.size(); ++l) deep += occupancy[l];

  // Every star on dt_max (Integration:fixed_step).
  DeviceParticles fp(*rt, p0);
  FixedStepIntegrator fixed(rt, solver, fp, units::G);
  fixed.compute_forces();
  const double f0 = energy_from(*rt, fp, fixed.acc_pot());
  double worst_fixed = 0;
  for (long s = 0; s < big_steps; s += every) {
    fixed.advance(every, cfg.dt_max);
    fixed.compute_forces();
    worst_fixed = std::max(worst_fixed, std::fabs(energy_from(*rt, fp, fixed.acc_pot()) / f0 - 1));
  }
  const long sub = 1L << finest;
  const double block_cost = static_cast<double>(block.particle_force_evaluations());
  const double fine_cost = static_cast<double>(p0.size()) * sub * big_steps;  // all on the finest level used
  std::printf("King N=%zu, 0.1 Gyr: block steps (dt_max 0.5 Myr, eta %.2f) max |dE/E| = %.2e (%.2e at the end) with "
              "%.3g force evaluations (%.2f of all on dt_max/%ld), levels 0-6 over the run: %zu %zu %zu %zu %zu %zu %zu; "
              "fixed dt_max: %.2e\n",
              p0.size(), cfg.eta, worst_block, end_block, block_cost, block_cost / fine_cost, sub, occupancy[0], occupancy[1], occupancy[2],
              occupancy[3], occupancy[4], occupancy[5], occupancy[6], worst_fixed);
  CHECK(deep > 0);  // really several levels
  CHECK(worst_block < worst_fixed);
  // The jerk criterion (removed; eta 0.2, eta_jerk 0.03) lost 2.6e-3 over 0.1 Gyr in this
  // GC, linearly.
  CHECK(worst_block < 3e-5);
  CHECK(block_cost < fine_cost);
  CHECK(block.time() == Approx(big_steps * cfg.dt_max));
}

namespace {

struct LongRun {
  std::vector<std::uint8_t> levels_seen;  // every level a particle held at a synchronisation
  Particles final;
  double worst_energy = 0, time = 0;
};

// The King GC of the test above on block steps `cfg`, prepared (forces and levels chosen).
struct KingOnBlocks {
  std::shared_ptr<gcstream::cl::Runtime> rt = test::runtime();
  DirectSolver solver{rt};
  DeviceParticles dp;
  BlockStepIntegrator block;
  explicit KingOnBlocks(const BlockStepConfig& cfg)
      : dp(*rt, sample_king()), block(rt, solver, dp, units::G, cfg) {
    block.prepare();
  }
  static Particles sample_king() {
    ic::KingParams k;
    k.particle_mass = 20;
    return ic::sample(ic::KingModel(k), 3, 0);
  }
};

// That GC advanced by `chunks` calls of advance(chunk) steps.
LongRun advance_king(const BlockStepConfig& cfg, long chunks, long chunk) {
  KingOnBlocks king(cfg);
  auto& rt = king.rt;
  auto& dp = king.dp;
  auto& block = king.block;
  const double e0 = energy_from(*rt, dp, block.acc_pot());
  LongRun r;
  for (long c = 0; c < chunks; ++c) {
    block.advance(chunk);
    r.worst_energy = std::max(r.worst_energy, std::fabs(energy_from(*rt, dp, block.acc_pot()) / e0 - 1));
    r.levels_seen.insert(r.levels_seen.end(), block.levels().begin(), block.levels().end());
  }
  r.final.resize(dp.n);
  dp.download(*rt, r.final);
  r.time = block.time();
  return r;
}

std::size_t differing(const Particles& a, const Particles& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    n += a.pos[i].x != b.pos[i].x || a.pos[i].y != b.pos[i].y || a.vel[i].z != b.vel[i].z;
  return n;
}

// dt_max 0.125 Myr with long_levels 2: steps of 0.5 Myr down to 0.125 / 2^4 Myr, spread
// over the levels by a small eta (and long_eta, as the default, half of it).
BlockStepConfig long_level_config() {
  BlockStepConfig cfg;
  cfg.dt_max = 0.125 / units::time_unit_myr;
  cfg.max_level = 4;
  cfg.long_levels = 2;
  cfg.eta = 0.06;
  cfg.long_eta = 0.03;  // the default's margin: half of eta
  return cfg;
}

// The levels the integrator chooses at the start for the King GC of advance_king.
std::vector<std::uint8_t> starting_levels(const BlockStepConfig& cfg) { return KingOnBlocks(cfg).block.levels(); }

}  // namespace

TEST_CASE("long levels are the hierarchy of a longer dt_max: bitwise its state where both synchronise",
          "[sim][block_step]") {
  // dt_max 0.5 Myr on levels 0-6 against dt_max 0.125 Myr with two long levels (0.5 and
  // 0.25 Myr) and 4 below: the same ticks and steps, synchronised every 0.5 Myr.
  BlockStepConfig fine = long_level_config();
  fine.long_eta = fine.eta;  // the plain criterion on the long levels too
  BlockStepConfig coarse = fine;
  coarse.dt_max = 0.5 / units::time_unit_myr;
  coarse.max_level = 6;
  coarse.long_levels = 0;
  const LongRun a = advance_king(coarse, 10, 5), b = advance_king(fine, 10, 20);
  CHECK(differing(a.final, b.final) == 0);
  CHECK(b.time == Approx(a.time).epsilon(1e-15));
  CHECK(a.levels_seen == b.levels_seen);
}

TEST_CASE("long levels meet every synchronisation point, keep the energy and take steps longer than dt_max",
          "[sim][block_step]") {
  // Synchronised every 3 steps of dt_max 0.125 Myr with steps up to 4 dt_max: the
  // long steps must be cut to meet every third tick of dt_max, and the energy still keep.
  const BlockStepConfig cfg = long_level_config();
  const long chunks = 60, chunk = 3;  // 22.5 Myr
  const LongRun r = advance_king(cfg, chunks, chunk);
  std::array<std::size_t, 7> occupancy{};
  for (auto l : r.levels_seen) ++occupancy[l];
  std::printf("King N=%zu synchronised every 3 dt_max (0.375 Myr), long levels 2: max |dE/E| = %.2e; levels 0-6 at "
              "synchronisations: %zu %zu %zu %zu %zu %zu %zu\n",
              r.final.size(), r.worst_energy, occupancy[0], occupancy[1], occupancy[2], occupancy[3], occupancy[4],
              occupancy[5], occupancy[6]);
  CHECK(r.time == Approx(chunks * chunk * cfg.dt_max).epsilon(1e-15));
  CHECK(occupancy[0] + occupancy[1] > 0);  // steps longer than dt_max were taken
  CHECK(r.worst_energy < 3e-5);
}

TEST_CASE("a step longer than dt_max needs the criterion at long_eta too, steps up to dt_max keep the plain eta",
          "[sim][block_step]") {
  // Level k of the plain criterion at eta (L) and at long_eta (L'), m = long_levels: the
  // rule gives max(L, min(L', m)) for every particle.
  BlockStepConfig plain = long_level_config();
  plain.eta = plain.long_eta = 0.1;  // at the start every star on a long level at 0.1, some at 0.05
  BlockStepConfig strict = plain;
  strict.eta = strict.long_eta = plain.eta / 2;
  BlockStepConfig margin = plain;
  margin.long_eta = plain.eta / 2;
  const auto l = starting_levels(plain), ls = starting_levels(strict), lm = starting_levels(margin);
  REQUIRE(l.size() == lm.size());
  std::size_t lifted = 0, long_plain = 0, long_margin = 0;
  for (std::size_t i = 0; i < l.size(); ++i) {
    const unsigned expected = std::max<unsigned>(l[i], std::min<unsigned>(ls[i], plain.long_levels));
    CHECK(lm[i] == expected);
    lifted += lm[i] != l[i];
    long_plain += l[i] < plain.long_levels;
    long_margin += lm[i] < plain.long_levels;
  }
  std::printf("King N=%zu, long levels 2: %zu particles on steps longer than dt_max at eta %.3f, %zu with long_eta "
              "%.4f (%zu lifted)\n", l.size(), long_plain, plain.eta, long_margin, margin.long_eta, lifted);
  CHECK(lifted > 0);       // the margin moved some particles off the long steps...
  CHECK(long_margin > 0);  // ...but not all
  // At long_levels 0 long_eta changes nothing.
  BlockStepConfig no_long = plain;
  no_long.long_levels = 0;
  BlockStepConfig no_long_margin = no_long;
  no_long_margin.long_eta = plain.eta / 2;
  CHECK(starting_levels(no_long) == starting_levels(no_long_margin));
}
