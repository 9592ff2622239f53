// Eddington inversion and Dehnen-sphere sampling against closed forms.
#include <catch2/catch.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "analysis/energy.h"
#include "ic/dehnen_sphere.h"
#include "ic/jeans.h"
#include "ic/stellar_component.h"
#include "potential/analytic.h"
#include "units.h"

using namespace gcstream;
using namespace gcstream::ic;

namespace {

// Dehnen (1993) closed-form DFs in units G = M = r0 = 1, eps = relative energy.
double hernquist_df(double e) {  // gamma = 1 (Hernquist 1990, eq. 17)
  const double q = std::sqrt(e);
  return 1 / (8 * std::sqrt(2.0) * std::pow(M_PI, 3)) * std::pow(1 - q * q, -2.5) *
         (3 * std::asin(q) + q * std::sqrt(1 - q * q) * (1 - 2 * q * q) * (8 * q * q * q * q - 8 * q * q - 3));
}
double dehnen0_df(double e) {  // gamma = 0
  const double x = 2 * e;
  return 3 / (2 * std::pow(M_PI, 3)) * (std::sqrt(x) * (3 - 2 * x) / (1 - x) - 3 * std::asinh(std::sqrt(x / (1 - x))));
}

// Exact unsoftened potential energy by a double pair sum.
double pair_energy(const Particles& p) {
  double w = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) w -= p.mass[i] * p.mass[j] / norm(p.pos[i] - p.pos[j]);
  return units::G * w;
}

}  // namespace

TEST_CASE("Eddington DF matches Dehnen's closed forms for gamma = 0 and 1 to < 1e-3", "[ic][eddington]") {
  for (double gamma : {0.0, 1.0}) {
    DehnenSphereParams p;
    p.mass = 1e8;
    p.r0 = 0.75;
    p.gamma = gamma;
    p.softening = 0;  // the closed forms are for the unsoftened potential
    const ErgodicDF df = dehnen_df(p);
    const double e_unit = units::G * p.mass / p.r0;
    const double f_unit = p.mass / std::pow(units::G * p.mass * p.r0, 1.5);
    const double psi0 = 1 / (2 - gamma);
    double worst = 0, worst_e = 0;
    for (double t = 0.01; t <= 0.99; t += 0.005) {  // eps / Psi0, away from both edges
      const double e = t * psi0;
      const double exact = gamma == 1 ? hernquist_df(e) : dehnen0_df(e);
      const double err = std::fabs(df.f(e * e_unit) / f_unit / exact - 1);
      if (err > worst) worst = err, worst_e = t;
    }
    std::printf("Eddington DF, Dehnen gamma=%.0f: max rel err %.2e vs closed form over eps/Psi0 = 0.01-0.99 (worst at %.3f)\n",
                gamma, worst, worst_e);
    CHECK(worst < 1e-3);
  }
}

TEST_CASE("sampled Dehnen spheres follow rho(r) (4 sigma per bin, KS at 1%) and are virialised", "[ic][eddington]") {
  for (double gamma : {0.0, 1.0, 1.5}) {
    DehnenSphereParams p;
    p.gamma = gamma;
    p.softening = 0;
    const std::size_t n = 20000;
    const auto t0 = std::chrono::steady_clock::now();
    const auto s = sample_dehnen_sphere(p, 12345 + static_cast<std::uint64_t>(10 * gamma), n);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const ErgodicDF df = dehnen_df(p);
    std::vector<double> r;
    for (const auto& x : s.particles.pos) r.push_back(norm(x));
    std::sort(r.begin(), r.end());
    auto cdf = [&](double x) { return std::min(1.0, df.enclosed_mass(x) / s.sampled_mass); };
    // KS statistic of the radii against the truncated model's M(<r).
    double D = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double c = cdf(r[i]);
      D = std::max({D, std::fabs(c - double(i) / n), std::fabs(c - double(i + 1) / n)});
    }
    // Bins in log r from 0.01 r0 to 50 r0; bins with fewer than 10 expected counts are merged outward.
    double worst_sigma = 0;
    int bins = 0;
    const int nb = 30;
    double lo = 0.01 * p.r0;
    for (int b = 1; b <= nb; ++b) {
      const double hi = 0.01 * p.r0 * std::pow(5000.0, double(b) / nb);
      const double expected = n * (cdf(hi) - cdf(lo));
      if (expected < 10 && b < nb) continue;
      const double got = std::upper_bound(r.begin(), r.end(), hi) - std::upper_bound(r.begin(), r.end(), lo);
      worst_sigma = std::max(worst_sigma, std::fabs(got - expected) / std::sqrt(expected));
      ++bins;
      lo = hi;
    }
    // Virial ratio, with its sampling noise from the spread of K over independent draws.
    const auto b0 = analysis::kinematic_budget(s.particles);
    const double W = pair_energy(s.particles);
    const double ratio = -2 * b0.kinetic / W;
    std::vector<double> ratios;
    for (std::uint64_t seed : {1, 2, 3, 4, 5}) {
      const auto si = sample_dehnen_sphere(p, seed, 4000);
      ratios.push_back(-2 * analysis::kinematic_budget(si.particles).kinetic / pair_energy(si.particles));
    }
    double mean = 0, var = 0;
    for (double x : ratios) mean += x / ratios.size();
    for (double x : ratios) var += (x - mean) * (x - mean) / (ratios.size() - 1);
    const double sigma = std::sqrt(var) * std::sqrt(4000.0 / n);  // scaled to N = 2e4
    std::printf("Dehnen gamma=%.1f N=%zu (%.2f s, r_trunc %.1f r0 at %.1f%% mass): KS D=%.4f (1%% critical %.4f), "
                "worst of %d bins %.2f sigma, 2K/|W| = %.4f +- %.4f\n",
                gamma, n, secs, s.truncation_radius / p.r0, 100 * s.mass_fraction, D, 1.63 / std::sqrt(double(n)),
                bins, worst_sigma, ratio, sigma);
    CHECK(D < 1.63 / std::sqrt(double(n)));
    CHECK(worst_sigma < 4);
    CHECK(std::fabs(ratio - 1) < 3 * sigma);
  }
}

TEST_CASE("sampling is reproducible and independent of the thread count", "[ic][eddington]") {
  DehnenSphereParams p;
  const auto df = dehnen_df(p);
  SampleOptions o;
  o.n = 3000;
  o.seed = 99;
  o.threads = 1;
  const auto a = sample_ergodic(df, o);
  o.threads = 2;
  const auto b = sample_ergodic(df, o);
  o.seed = 100;
  const auto c = sample_ergodic(df, o);
  CHECK(a.particles.pos[1234].x == b.particles.pos[1234].x);
  CHECK(a.particles.vel[2999].z == b.particles.vel[2999].z);
  CHECK(a.particles.pos[1234].x != c.particles.pos[1234].x);
}

TEST_CASE("impossible Dehnen parameters are refused naming the parameter", "[ic][eddington]") {
  DehnenSphereParams p;
  p.gamma = 3.0;
  CHECK_THROWS_WITH(sample_dehnen_sphere(p, 1, 10), Catch::Contains("gamma"));
  p.gamma = 1;
  p.mass = -1;
  CHECK_THROWS_WITH(sample_dehnen_sphere(p, 1, 10), Catch::Contains("M"));
  p.mass = 1e8;
  p.r0 = 0;
  CHECK_THROWS_WITH(sample_dehnen_sphere(p, 1, 10), Catch::Contains("r0"));
  p.r0 = 0.75;
  p.particle_mass = 0;
  CHECK_THROWS_WITH(sample_dehnen_sphere(p, 1, 10), Catch::Contains("particle_mass"));
}

TEST_CASE("the stellar component inside the subhalo follows its density and the two-component Jeans dispersion",
          "[ic][eddington]") {
  ic::StellarComponentParams stars;  // 1e5 Msun, 0.5 kpc, gamma = 0
  ic::DehnenSphereParams halo;       // SCu
  const auto s = ic::sample_stellar_component(stars, halo, 31, 40000);
  const auto df = ic::stellar_component_df(stars, halo);
  std::vector<double> r;
  for (const auto& x : s.particles.pos) r.push_back(norm(x));
  std::sort(r.begin(), r.end());
  double D = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double c = std::min(1.0, df.enclosed_mass(r[i]) / s.sampled_mass);
    D = std::max({D, std::fabs(c - double(i) / r.size()), std::fabs(c - double(i + 1) / r.size())});
  }
  // Velocity dispersion in shells against the isotropic Jeans equation in the total potential.
  const potential::Dehnen star_pot(stars.mass, stars.r0, stars.gamma), halo_pot(halo.mass, halo.r0, halo.gamma);
  double worst = 0;
  for (double rs : {0.2, 0.5, 1.0, 2.0}) {
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      const double ri = norm(s.particles.pos[i]);
      if (ri > 0.85 * rs && ri < 1.15 * rs) sum += dot(s.particles.vel[i], s.particles.vel[i]) / 3, ++n;
    }
    const double jeans = ic::jeans_sigma_r([&](double x) { return star_pot.density_r(x); },
                                           [&](double x) { return star_pot.dphi_dr(x) + halo_pot.dphi_dr(x); }, rs);
    const double ratio = std::sqrt(sum / n) / jeans;
    const double noise = 1 / std::sqrt(2.0 * n);  // relative error of a dispersion from n stars
    std::printf("stellar component: r = %.1f kpc, %d stars, sigma %.3f km/s vs Jeans %.3f (ratio %.4f +- %.4f)\n", rs, n,
                std::sqrt(sum / n), jeans, ratio, noise);
    worst = std::max(worst, std::fabs(ratio - 1) / noise);
  }
  std::printf("stellar component: KS D = %.4f (1%% critical %.4f), worst dispersion deviation %.2f sigma\n", D,
              1.63 / std::sqrt(double(r.size())), worst);
  CHECK(D < 1.63 / std::sqrt(double(r.size())));
  CHECK(worst < 4);
}
