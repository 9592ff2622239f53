// The cell-cell solver's error as a function of its opening angle and expansion order
// (its agreement with the host direct sum on every body: test_tree_accuracy.cpp).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <vector>

#include "gravity/fmm_solver.h"
#include "support/force_check.h"
#include "support/test_runtime.h"
#include "tree_bodies.h"
#include "units.h"

using namespace gcstream;

TEST_CASE("fmm error decreases monotonically with its opening angle", "[tree][fmm]") {
  auto rt = test::runtime();
  const Particles p = test::king_in_subhalo(1000, 10000, 21);
  const auto sample = test::sample_indices(p.size(), 1500, 3);
  double last_median = INFINITY, last_p99 = INFINITY;
  for (double theta : {0.9, 0.8, 0.7, 0.6, 0.5, 0.4}) {
    FmmConfig c;
    c.theta = theta;
    FmmSolver solver(rt, c);
    const auto e = test::errors_on_sample(test::device_forces(solver, p, units::G), p, units::G, sample);
    const auto s = solver.last_stats();
    std::printf("fmm theta=%.1f %s; %.0f pairs + %.1f cells per particle\n", theta, e.summary().c_str(),
                s.particle_interactions, s.cell_interactions);
    INFO("theta " << theta << ": " << e.summary());
    CHECK(e.median_acc < last_median);
    CHECK(e.p99_acc < last_p99);
    last_median = e.median_acc;
    last_p99 = e.p99_acc;
  }
}

TEST_CASE("fmm target_theta lowers the error at a wide opening angle", "[tree][fmm]") {
  // The local expansion's truncation at the targets, ~(b_T / d)^(order + 1), sets the
  // 99th percentile at theta 0.9 (large outer target cells, a massive central source);
  // 1 leaves theta alone in charge of sources no heavier than the target cell.
  auto rt = test::runtime();
  const Particles p = test::king_in_subhalo(1000, 10000, 21);
  const auto sample = test::sample_indices(p.size(), 1500, 3);
  double last_p99 = INFINITY, last_cells = 0;
  for (double target_theta : {1.0, 0.5, 0.35}) {
    FmmConfig c;
    c.theta = 0.9;
    c.target_theta = target_theta;
    FmmSolver solver(rt, c);
    const auto e = test::errors_on_sample(test::device_forces(solver, p, units::G), p, units::G, sample);
    const auto s = solver.last_stats();
    std::printf("fmm theta=0.9 target_theta=%.2f %s; %.0f pairs + %.1f cells per particle\n", target_theta,
                e.summary().c_str(), s.particle_interactions, s.cell_interactions);
    INFO("target_theta " << target_theta << ": " << e.summary());
    CHECK(e.p99_acc < last_p99);
    CHECK(s.cell_interactions > last_cells);  // the criterion defers cells to smaller targets
    last_p99 = e.p99_acc;
    last_cells = s.cell_interactions;
  }
}

TEST_CASE("fmm holds a massive source to a tighter target limit: sparse outskirts stay accurate", "[tree][fmm]") {
  // A compact clump of 1e6 Msun and a sparse shell of 1 Msun particles 0.5-1.5 kpc out:
  // the shell's force is the clump's. Its large target cells see the clump at b_T / d
  // ~0.3-0.5, where an expansion's truncation costs percents of that force; the limit
  // target_theta (M_T / M_S)^(1/5) (~0.1 for a shell cell) leaves the clump to the
  // leaves' M2P. (A plain b_T / d <= target_theta gave the shell p99 4.9e-3 here, this
  // limit 5.2e-4.)
  auto rt = test::runtime();
  Particles p = test::plummer_body(4000, 41);
  std::vector<std::uint32_t> shell;
  for (std::size_t i = 0; i < 600; ++i) {
    const double u = (i + 0.5) / 600, z = 1 - 2 * u, phi = 2.39996323 * i, r = 0.5 + std::fmod(0.618034 * i, 1.0);
    const double s = std::sqrt(1 - z * z);
    shell.push_back(static_cast<std::uint32_t>(p.size()));
    p.push_back({r * s * std::cos(phi), r * s * std::sin(phi), r * z}, {}, 1.0, 0.001);
  }
  FmmConfig c;
  c.theta = 1.0;
  c.target_theta = 0.7;
  FmmSolver solver(rt, c);
  const auto e = test::errors_on_sample(test::device_forces(solver, p, units::G), p, units::G, shell);
  std::printf("fmm theta=1 target_theta=0.7, shell around a clump: %s\n", e.summary().c_str());
  INFO(e.summary());
  CHECK(e.p99_acc < 1.5e-3);
}

TEST_CASE("fmm error falls with the expansion order", "[tree][fmm]") {
  // At a wide angle, where the local expansions' truncation (theta^(order+1)) dominates;
  // octupole sources, so that the sources' own truncation does not cap the leaves' M2P
  // (in the expansions they enter to total order |n| + |k| <= order). The
  // median falls at every order; the 99th percentile up to order 5, where it meets the
  // floor of the sources the target limit leaves to the leaves (M2P: order 6 within 5%).
  auto rt = test::runtime();
  const Particles p = test::king_in_subhalo(1000, 10000, 23);
  const auto sample = test::sample_indices(p.size(), 1000, 4);
  double last_median = INFINITY, last_p99 = INFINITY;
  for (unsigned order : {2u, 3u, 4u, 5u, 6u}) {
    FmmConfig c;
    c.order = order;
    c.theta = 0.8;
    c.target_theta = 1.0;
    c.source_order = 3;
    FmmSolver solver(rt, c);
    const auto e = test::errors_on_sample(test::device_forces(solver, p, units::G), p, units::G, sample);
    std::printf("fmm order=%u theta=%.2f %s\n", order, c.theta, e.summary().c_str());
    INFO("order " << order << ": " << e.summary());
    CHECK(e.median_acc < last_median);
    if (order <= 5)
      CHECK(e.p99_acc < last_p99);
    else
      CHECK(e.p99_acc < 1.05 * last_p99);
    last_median = e.median_acc;
    last_p99 = e.p99_acc;
  }
}

TEST_CASE("fmm octupole sources lower the median error at a given opening angle", "[tree][fmm]") {
  // The octupole is the sources' first neglected term with quadrupoles alone; the 99th
  // percentile comes from the targets' side (theta^(order+1)) and need not fall.
  auto rt = test::runtime();
  const Particles p = test::king_in_subhalo(1000, 10000, 29);
  const auto sample = test::sample_indices(p.size(), 1000, 6);
  double median[2] = {0, 0};
  for (unsigned source_order : {2u, 3u}) {
    FmmConfig c;
    c.theta = 0.6;
    c.source_order = source_order;
    FmmSolver solver(rt, c);
    const auto e = test::errors_on_sample(test::device_forces(solver, p, units::G), p, units::G, sample);
    std::printf("fmm %s %s\n", c.describe().c_str(), e.summary().c_str());
    median[source_order - 2] = e.median_acc;
    CHECK(e.p99_acc <= 3e-2);
  }
  CHECK(median[1] < 0.8 * median[0]);
}

TEST_CASE("fmm cells of two softenings take expansions, a third is left to the leaves", "[tree][fmm]") {
  // A GC's 2 pc stars among 20 pc DM particles fill every cell near the GC with both
  // softenings: each softening gets an expansion of its own (before, those cells were
  // summed target by target all the way down, 51 s per evaluation of the 1.43e5 body).
  // A third softening has no slot: its cells pass their sources down to the leaves, whose
  // sources are evaluated at each target (M2P) in its own softening, still accurate.
  auto rt = test::runtime();
  Particles p = test::mixed_particles(20000, 31);
  const auto sample = test::sample_indices(p.size(), 1000, 5);
  FmmSolver solver(rt);
  const auto two = test::errors_on_sample(test::device_forces(solver, p, units::G), p, units::G, sample);
  const TreeStats two_stats = solver.last_stats();
  for (std::size_t i = 0; i < p.size(); i += 7) p.softening[i] = 0.006;
  const auto three = test::errors_on_sample(test::device_forces(solver, p, units::G), p, units::G, sample);
  const TreeStats three_stats = solver.last_stats();
  const auto m2l = [](const TreeStats& s) { return s.cell_interactions - s.target_expansions; };
  std::printf("fmm two softenings %s, %.1f M2L + %.1f M2P per target; three: %s, %.1f M2L + %.1f M2P\n",
              two.summary().c_str(), m2l(two_stats), two_stats.target_expansions, three.summary().c_str(),
              m2l(three_stats), three_stats.target_expansions);
  CHECK(m2l(two_stats) > 0.0);
  CHECK(m2l(three_stats) < 0.5 * m2l(two_stats));
  CHECK(three_stats.target_expansions > 1.5 * two_stats.target_expansions);
  for (const auto& e : {two, three}) {
    CHECK(e.median_acc <= 1e-3);
    CHECK(e.p99_acc <= 1e-2);
  }
}
