#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "ic/king.h"
#include "units.h"

using gcstream::Particles;
using gcstream::ic::KingModel;
using gcstream::ic::KingParams;
using gcstream::units::G;

namespace {

constexpr double kPi = 3.14159265358979323846;

KingModel king(double W0) {
  KingParams p;
  p.W0 = W0;
  return KingModel(p);
}

// Composite Simpson rule with n (even) intervals.
template <class F>
double simpson(F f, double a, double b, int n) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3.0;
}

double radius(const gcstream::Vec3& x) { return gcstream::norm(x); }

// 2K / |W| with W the exact, unsoftened pair sum.
double virial_ratio(const Particles& p) {
  double K = 0, pair = 0;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    K += 0.5 * p.mass[i] * gcstream::dot(p.vel[i], p.vel[i]);
    double s = 0;
    for (std::size_t j = i + 1; j < n; ++j) s += p.mass[j] / radius(p.pos[i] - p.pos[j]);
    pair += p.mass[i] * s;
  }
  return 2.0 * K / (G * pair);
}

}  // namespace

TEST_CASE("King concentration matches King (1966)", "[ic][king]") {
  const auto t0 = std::chrono::steady_clock::now();
  const KingModel gc;
  std::printf("King model solved in %.4f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  std::printf("King W0 = 2.5: c = %.4f, r_K = %.5f kpc, r_h = %.5f kpc, sigma = %.4f km/s, rho0 = %.4g Msun/kpc^3\n",
              gc.concentration(), gc.king_radius(), gc.half_mass_radius(), gc.sigma(), gc.rho0());
  CHECK(gc.concentration() == Approx(0.59).margin(0.01));
  // Literature values (King 1966; e.g. Binney & Tremaine 2008 fig. 4.10).
  const double c3 = king(3).concentration(), c6 = king(6).concentration();
  const double c7 = king(7).concentration(), c9 = king(9).concentration(), c12 = king(12).concentration();
  std::printf("King c: W0 = 3: %.4f, 6: %.4f, 7: %.4f, 9: %.4f, 12: %.4f\n", c3, c6, c7, c9, c12);
  CHECK(c3 == Approx(0.67).margin(0.02));
  CHECK(c6 == Approx(1.26).margin(0.02));
  CHECK(c7 == Approx(1.53).margin(0.02));
  CHECK(c9 == Approx(2.1).margin(0.05));
  CHECK(c12 == Approx(2.74).margin(0.02));
  // The definitions hang together.
  CHECK(gc.rho(0) == Approx(gc.rho0()).epsilon(1e-12));
  CHECK(gc.king_radius() * gc.king_radius() ==
        Approx(9 * gc.sigma() * gc.sigma() / (4 * kPi * G * gc.rho0())).epsilon(1e-12));
  CHECK(gc.mass_within(gc.half_mass_radius()) == Approx(0.5 * gc.params().mass).epsilon(1e-10));
}

TEST_CASE("King model is internally consistent", "[ic][king]") {
  for (double W0 : {2.5, 6.0, 12.0}) {
    const KingModel m = king(W0);
    const double M = m.params().mass, rt = m.tidal_radius();
    CHECK(m.mass_within(rt) == Approx(M).epsilon(1e-12));
    // M(<r_t) from Gauss's law against the integral of the density.
    const double integral = simpson([&](double r) { return 4 * kPi * r * r * m.rho(r); }, 0, rt, 200000);
    std::printf("King W0 = %g: integral of rho / M - 1 = %.3g\n", W0, integral / M - 1);
    CHECK(integral / M == Approx(1).epsilon(1e-6));
    // Poisson: 4th-order finite-difference Laplacian of Phi against 4 pi G rho.
    double worst = 0;
    for (double f : {0.002, 0.01, 0.05, 0.1, 0.3, 0.5, 0.7}) {
      const double r = f * rt, h = 1e-3 * r;
      auto phi = [&](double k) { return m.potential(r + k * h); };
      const double d1 = (-phi(2) + 8 * phi(1) - 8 * phi(-1) + phi(-2)) / (12 * h);
      const double d2 = (-phi(2) + 16 * phi(1) - 30 * phi(0) + 16 * phi(-1) - phi(-2)) / (12 * h * h);
      const double err = std::abs((d2 + 2 * d1 / r) / (4 * kPi * G * m.rho(r)) - 1);
      worst = std::max(worst, err);
      CHECK(err < 1e-5);
    }
    std::printf("King W0 = %g: worst relative Poisson residual %.3g\n", W0, worst);
    // Phi and its slope are continuous at r_t.
    const double in = m.potential(rt * (1 - 1e-12)), out = m.potential(rt * (1 + 1e-12));
    CHECK(std::abs(in - out) < 1e-9 * std::abs(m.phi_t()));
    const double hs = 1e-6 * rt;
    const double slope_in = (m.potential(rt) - m.potential(rt - hs)) / hs;
    CHECK(slope_in == Approx(G * M / (rt * rt)).epsilon(1e-5));
    CHECK(m.W(rt) == 0);
    CHECK(m.rho(1.5 * rt) == 0);
    CHECK(m.potential(2 * rt) == Approx(-G * M / (2 * rt)));
  }
}

TEST_CASE("King DF reproduces the density", "[ic][king]") {
  for (double W0 : {2.5, 6.0}) {
    const KingModel m = king(W0);
    double worst = 0;
    for (double f : {0.0, 0.05, 0.2, 0.5, 0.8, 0.95}) {
      const double r = f * m.tidal_radius(), phi = m.potential(r);
      const double vmax = std::sqrt(2 * m.psi(r));
      const double rho = simpson([&](double v) { return 4 * kPi * v * v * m.df(phi + 0.5 * v * v); }, 0, vmax, 4000);
      const double err = std::abs(rho / m.rho(r) - 1);
      worst = std::max(worst, err);
      CHECK(err < 1e-6);
    }
    std::printf("King W0 = %g: worst relative DF-density mismatch %.3g\n", W0, worst);
    CHECK(m.df(m.phi_t()) == 0);
  }
}

TEST_CASE("King sample follows the model profile", "[ic][king]") {
  const KingModel m;
  const auto t0 = std::chrono::steady_clock::now();
  const Particles p = sample(m, 1);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::size_t n = p.size();
  std::printf("King sample: %zu particles in %.4f s\n", n, secs);
  REQUIRE(n == 10000);
  CHECK(p.mass[0] == Approx(5.0));
  CHECK(p.softening[0] == 0.002);

  std::vector<double> r(n);
  for (std::size_t i = 0; i < n; ++i) r[i] = radius(p.pos[i]);
  std::sort(r.begin(), r.end());
  const double M = m.params().mass;

  // KS statistic of M(<r) against the model.
  double D = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double F = m.mass_within(r[i]) / M;
    D = std::max({D, std::abs(F - double(i) / n), std::abs(F - double(i + 1) / n)});
  }
  const double D_crit = 1.63 / std::sqrt(double(n));
  std::printf("King sample: KS D = %.4f (1%% critical %.4f)\n", D, D_crit);
  CHECK(D < D_crit);

  // Log bins from 0.01 r_K to r_t (plus everything inside); bins expecting < 10 stars
  // are merged outward so the Poisson error is meaningful.
  const int nb = 25;
  const double lo = 0.01 * m.king_radius(), hi = m.tidal_radius();
  std::vector<double> edges{0.0};
  for (int b = 0; b <= nb; ++b) edges.push_back(lo * std::pow(hi / lo, double(b) / nb));
  edges.back() = 1e30;  // catch stars nudged past r_t by the centre-of-mass shift
  double worst = 0, prev_m = 0;
  std::size_t start = 0, counted = 0, used = 0;
  for (std::size_t e = 1; e < edges.size(); ++e) {
    const double expect = n * (m.mass_within(edges[e]) - prev_m) / M;
    if (expect < 10 && e + 1 < edges.size()) continue;
    const std::size_t end = std::lower_bound(r.begin(), r.end(), edges[e]) - r.begin();
    const double z = (double(end - start) - expect) / std::sqrt(expect);
    worst = std::max(worst, std::abs(z));
    CHECK(std::abs(z) < 4);
    counted += end - start;
    start = end;
    prev_m = m.mass_within(edges[e]);
    ++used;
  }
  CHECK(counted == n);
  std::printf("King sample: %zu radial bins, worst deviation %.2f sigma\n", used, worst);

  // Speeds below the local escape speed (within the centre-of-mass drift).
  double worst_v = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double rr = radius(p.pos[i]);
    if (rr < 0.9 * m.tidal_radius())
      worst_v = std::max(worst_v, gcstream::norm(p.vel[i]) / std::sqrt(2 * (m.phi_t() - m.potential(rr)) + 1e-30));
  }
  CHECK(worst_v < 1.05);
}

TEST_CASE("King sample is in virial equilibrium", "[ic][king]") {
  const KingModel m;
  std::vector<double> q;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) q.push_back(virial_ratio(sample(m, seed)));
  double mean = 0, var = 0;
  for (double x : q) mean += x / q.size();
  for (double x : q) var += (x - mean) * (x - mean) / (q.size() - 1);
  const double sd = std::sqrt(var);
  std::printf("King virial 2K/|W|: seed 1 %.4f, mean of 10 %.4f, scatter %.4f\n", q[0], mean, sd);
  CHECK(std::abs(q[0] - 1) < 3 * sd);
  CHECK(std::abs(mean - 1) < 3 * sd / std::sqrt(double(q.size())));
}

TEST_CASE("King sample is reproducible", "[ic][king]") {
  const KingModel m;
  const Particles a = sample(m, 7, 2000), b = sample(m, 7, 2000), c = sample(m, 8, 2000);
  bool same = true, differ = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    same = same && a.pos[i].x == b.pos[i].x && a.pos[i].y == b.pos[i].y && a.pos[i].z == b.pos[i].z &&
           a.vel[i].x == b.vel[i].x && a.vel[i].y == b.vel[i].y && a.vel[i].z == b.vel[i].z;
    differ = differ || a.pos[i].x != c.pos[i].x;
  }
  CHECK(same);
  CHECK(differ);
}

TEST_CASE("King parameters are validated", "[ic][king]") {
  using Catch::Matchers::Contains;
  auto with = [](auto set) {
    KingParams p;
    set(p);
    return p;
  };
  CHECK_THROWS_WITH(KingModel(with([](KingParams& p) { p.W0 = 0; })), Contains("W0") && Contains("(0, 15]"));
  CHECK_THROWS_WITH(KingModel(with([](KingParams& p) { p.W0 = 16; })), Contains("W0") && Contains("(0, 15]"));
  CHECK_THROWS_WITH(KingModel(with([](KingParams& p) { p.r_t = 0; })), Contains("r_t") && Contains("> 0"));
  CHECK_THROWS_WITH(KingModel(with([](KingParams& p) { p.r_t = -1; })), Contains("r_t") && Contains("> 0"));
  CHECK_THROWS_WITH(KingModel(with([](KingParams& p) { p.mass = 0; })), Contains("mass") && Contains("> 0"));
  CHECK_THROWS_WITH(KingModel(with([](KingParams& p) { p.mass = -5; })), Contains("mass") && Contains("> 0"));
  CHECK_THROWS_WITH(KingModel(with([](KingParams& p) { p.particle_mass = 1e6; })),
                    Contains("particle_mass") && Contains("(0, mass]"));
  CHECK_THROWS_AS(KingModel(with([](KingParams& p) { p.W0 = 16; })), std::invalid_argument);
  CHECK_NOTHROW(KingModel(with([](KingParams& p) { p.W0 = 15; })));
}
