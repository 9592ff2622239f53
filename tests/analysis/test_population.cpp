// Eq. 1 population statistics: the grid posterior against the truth over many seeded
// replicas, the ensemble sampler against the grid.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>

#include "analysis/population.h"
#include "analysis/population_sampler.h"

using namespace gcstream::analysis;

namespace {

// n draws of a Gaussian (mean, dispersion), each measured with its own error in [err_lo, err_hi].
Measurements draw_population(std::size_t n, double mean, double dispersion, double err_lo, double err_hi,
                             std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(err_lo, err_hi);
  Measurements m;
  for (std::size_t i = 0; i < n; ++i) {
    const double err = uniform(rng);
    m.x.push_back(mean + dispersion * normal(rng) + err * normal(rng));
    m.err.push_back(err);
  }
  return m;
}

bool covers(const Interval& i, double truth) { return i.p16 <= truth && truth <= i.p84; }

// Monte Carlo standard error of a posterior quantile from n_eff independent samples of a
// distribution of standard deviation sd (Gaussian approximation: sqrt(q(1-q)/n) / density).
double quantile_error(double q, double sd, double n_eff) {
  const double z = q == 0.5 ? 0.0 : 0.994458;  // Phi^-1(0.84)
  const double density = std::exp(-0.5 * z * z) / (std::sqrt(2 * M_PI) * sd);
  return std::sqrt(q * (1 - q) / n_eff) / density;
}

struct Fits {
  PosteriorGrid grid;
  SamplerResult sampler;
};

// The same posterior on the grid and by the sampler.
Fits fit_both(const Measurements& m, DispersionPrior prior, std::size_t steps = 3000, std::uint64_t seed = 1) {
  GridOptions go;
  go.prior = prior;
  SamplerOptions so;
  so.prior = prior;
  so.steps = steps;
  so.seed = seed;
  return {posterior_grid(m, go), sample_posterior(m, so)};
}

}  // namespace

TEST_CASE("eq. 1 log-likelihood matches the closed form", "[population]") {
  const Measurements m{{1.0, 2.0, 4.0}, {0.5, 1.0, 2.0}};
  const double mean = 2.5, disp = 1.5;
  double expect = 0;
  for (int i = 0; i < 3; ++i) {
    const double s2 = disp * disp + m.err[i] * m.err[i];
    expect += -std::log(std::sqrt(2 * M_PI * s2)) - (m.x[i] - mean) * (m.x[i] - mean) / (2 * s2);
  }
  CHECK(eq1_log_likelihood(m, mean, disp) == Approx(expect).epsilon(1e-14));
  CHECK(log_dispersion_prior(m, 0.0, DispersionPrior::flat) == -INFINITY);
  CHECK(log_dispersion_prior(m, -1.0, DispersionPrior::jeffreys) == -INFINITY);
  // Jeffreys: sigma sqrt(2 sum 1/s_i^4) -> 1/sigma (times sqrt(2n)) when sigma >> delta_i.
  CHECK(std::exp(log_dispersion_prior(m, 1e4, DispersionPrior::jeffreys)) == Approx(std::sqrt(6.0) / 1e4).epsilon(1e-6));
}

TEST_CASE("bad measurements are refused with a reason", "[population]") {
  CHECK_THROWS_WITH(check_measurements({{1, 2}, {1, 1}}), Catch::Contains("at least 3"));
  CHECK_THROWS_WITH(check_measurements({{1, 2, NAN}, {1, 1, 1}}), Catch::Contains("not finite"));
  CHECK_THROWS_WITH(check_measurements({{1, 2, 3}, {1, 0, 1}}), Catch::Contains("positive"));
  CHECK_THROWS_WITH(check_measurements({{1, 2, 3}, {1, -1, 1}}), Catch::Contains("positive"));
}

TEST_CASE("grid 16-84 intervals cover the truth in 68 +- 5% of 1000 replicas", "[population]") {
  // 20-60 streams each, heteroscedastic errors comparable to the dispersion. 1000 replicas
  // (not 200) make +-5% a 3.4-sigma binomial bound; the grid takes ~3 ms a replica.
  GridOptions o;
  o.cells = 100;
  const double mean = 50, disp = 8;
  int mean_hits = 0, disp_hits = 0;
  const int replicas = 1000;
  std::mt19937_64 sizes(7);
  for (int r = 0; r < replicas; ++r) {
    const std::size_t n = 20 + sizes() % 41;
    const auto m = draw_population(n, mean, disp, 2.0, 12.0, 1000 + r);
    const auto g = posterior_grid(m, o);
    mean_hits += covers(g.summary.mean, mean);
    disp_hits += covers(g.summary.dispersion, disp);
  }
  std::printf("coverage of 16-84 intervals over %d replicas: <x> %.1f%%, sigma_x %.1f%%\n", replicas,
              100.0 * mean_hits / replicas, 100.0 * disp_hits / replicas);
  CHECK(std::abs(mean_hits / double(replicas) - 0.68) < 0.05);
  CHECK(std::abs(disp_hits / double(replicas) - 0.68) < 0.05);
}

TEST_CASE("the grid is converged in its resolution", "[population]") {
  const auto m = draw_population(40, 10, 2, 0.5, 3, 3);
  GridOptions coarse, fine;
  coarse.cells = 100, fine.cells = 400;
  const auto a = posterior_grid(m, coarse), b = posterior_grid(m, fine);
  const double width = b.summary.mean.p84 - b.summary.mean.p16, dwidth = b.summary.dispersion.p84 - b.summary.dispersion.p16;
  CHECK(std::abs(a.summary.mean.median - b.summary.mean.median) < 0.01 * width);
  CHECK(std::abs(a.summary.dispersion.median - b.summary.dispersion.median) < 0.01 * dwidth);
  CHECK(std::abs(a.summary.dispersion.p84 - b.summary.dispersion.p84) < 0.01 * dwidth);
}

TEST_CASE("the ensemble sampler agrees with the grid within its Monte Carlo error", "[population]") {
  struct Case {
    std::size_t n;
    double disp, err_lo, err_hi;
    DispersionPrior prior;
  };
  for (const auto& c : {Case{20, 5, 1, 4, DispersionPrior::flat}, Case{60, 2, 1, 3, DispersionPrior::jeffreys},
                        Case{150, 10, 2, 8, DispersionPrior::flat}}) {
    const auto m = draw_population(c.n, 100, c.disp, c.err_lo, c.err_hi, 11 * c.n);
    const auto [g, s] = fit_both(m, c.prior, 3000, c.n);
    INFO("n = " << c.n << ", prior " << prior_name(c.prior) << ": acceptance " << s.acceptance << ", tau " << s.tau_mean
                << " / " << s.tau_dispersion << ", n_eff " << s.effective_samples);
    std::printf("sampler vs grid, n = %zu (%s): <x> %.3f vs %.3f, sigma_x %.3f [%.3f, %.3f] vs %.3f [%.3f, %.3f]; "
                "acceptance %.2f, tau %.1f/%.1f steps, n_eff %.0f\n",
                c.n, prior_name(c.prior), s.summary.mean.median, g.summary.mean.median, s.summary.dispersion.median,
                s.summary.dispersion.p16, s.summary.dispersion.p84, g.summary.dispersion.median, g.summary.dispersion.p16,
                g.summary.dispersion.p84, s.acceptance, s.tau_mean, s.tau_dispersion, s.effective_samples);
    CHECK(s.long_enough);
    CHECK(s.acceptance > 0.2);
    CHECK(s.acceptance < 0.9);
    for (const auto& [sampled, exact] : {std::pair{s.summary.mean, g.summary.mean}, std::pair{s.summary.dispersion, g.summary.dispersion}}) {
      const double sd = 0.5 * (exact.p84 - exact.p16);
      CHECK(std::abs(sampled.median - exact.median) < 4 * quantile_error(0.5, sd, s.effective_samples));
      CHECK(std::abs(sampled.p16 - exact.p16) < 4 * quantile_error(0.16, sd, s.effective_samples));
      CHECK(std::abs(sampled.p84 - exact.p84) < 4 * quantile_error(0.84, sd, s.effective_samples));
    }
    CHECK(s.mean_samples.size() == SamplerOptions{}.max_samples);
  }
}

TEST_CASE("sigma_x -> 0 when the scatter is all measurement error, and the sampler follows it there", "[population]") {
  const auto m = draw_population(80, 20, 0.0, 1.0, 3.0, 5);
  for (auto prior : {DispersionPrior::flat, DispersionPrior::jeffreys}) {
    const auto [g, s] = fit_both(m, prior);
    std::printf("no intrinsic scatter (%s): grid sigma_x %.3f [%.3f, %.3f], sampler %.3f [%.3f, %.3f], acceptance %.2f, "
                "tau %.1f\n",
                prior_name(prior), g.summary.dispersion.median, g.summary.dispersion.p16, g.summary.dispersion.p84,
                s.summary.dispersion.median, s.summary.dispersion.p16, s.summary.dispersion.p84, s.acceptance,
                s.tau_dispersion);
    CHECK(g.dispersion_lo() < 1e-3);        // the grid reaches down towards the boundary
    CHECK(g.summary.dispersion.p84 < 0.6);  // well below the errors of 1-3
    CHECK(s.summary.dispersion.p84 < 0.6);
    const double sd = 0.5 * (g.summary.dispersion.p84 - g.summary.dispersion.p16);
    CHECK(std::abs(s.summary.dispersion.median - g.summary.dispersion.median) <
          4 * quantile_error(0.5, sd, s.effective_samples));
    CHECK(std::abs(s.summary.dispersion.p84 - g.summary.dispersion.p84) <
          4 * quantile_error(0.84, sd, s.effective_samples));
    // Not stuck: the walkers keep moving and the chain is long against its correlation time.
    CHECK(s.acceptance > 0.2);
    CHECK(s.long_enough);
  }
}

TEST_CASE("a short chain is flagged as shorter than 50 autocorrelation times", "[population]") {
  const auto m = draw_population(30, 0, 1, 0.5, 1, 9);
  SamplerOptions so;
  so.steps = 120;
  const auto s = sample_posterior(m, so);
  CHECK_FALSE(s.long_enough);
  CHECK(std::isfinite(s.tau_mean));
}

TEST_CASE("the autocorrelation time of an AR(1) chain is (1 + phi) / (1 - phi)", "[population]") {
  const double phi = 0.8;
  std::mt19937_64 rng(4);
  std::normal_distribution<double> normal;
  std::vector<std::vector<double>> chains(16, std::vector<double>(20000));
  for (auto& c : chains) {
    double x = 0;
    for (auto& v : c) v = x = phi * x + normal(rng);
  }
  CHECK(integrated_autocorrelation_time(chains) == Approx((1 + phi) / (1 - phi)).epsilon(0.05));
}

TEST_CASE("3 and 4 streams: the heavy-tailed posterior is still gridded, and the sampler agrees", "[population]") {
  // With the flat prior and 3 streams the marginals fall only as sigma_x^-2: the grid in
  // (t, ln sigma_x) must still hold it, and a long chain must find the same percentiles.
  for (const auto& m : {Measurements{{100, 130, 90}, {10, 10, 20}}, Measurements{{100, 101, 99, 120}, {10, 10, 10, 5}}})
    for (auto prior : {DispersionPrior::flat, DispersionPrior::jeffreys}) {
      const auto [g, s] = fit_both(m, prior, 40000);
      INFO("n = " << m.size() << ", " << prior_name(prior) << ": tau " << s.tau_mean << ", n_eff " << s.effective_samples);
      CHECK(s.long_enough);
      for (const auto& [sampled, exact] : {std::pair{s.summary.mean, g.summary.mean}, std::pair{s.summary.dispersion, g.summary.dispersion}}) {
        // Heavy tails: bound the error by the 16-84 half-widths on each side.
        const double lower = exact.median - exact.p16, upper = exact.p84 - exact.median;
        CHECK(std::abs(sampled.median - exact.median) < 4 * quantile_error(0.5, 0.5 * (lower + upper), s.effective_samples));
        CHECK(std::abs(sampled.p16 - exact.p16) < 4 * quantile_error(0.16, lower, s.effective_samples));
        CHECK(std::abs(sampled.p84 - exact.p84) < 4 * quantile_error(0.84, upper, s.effective_samples));
      }
    }
}

TEST_CASE("the grid is converged in its resolution when sigma_x runs to 0", "[population]") {
  const auto m = draw_population(80, 20, 0.0, 1.0, 3.0, 5);
  GridOptions coarse, fine;
  coarse.cells = 200, fine.cells = 800;
  const auto a = posterior_grid(m, coarse), b = posterior_grid(m, fine);
  const double width = b.summary.dispersion.p84 - b.summary.dispersion.p16;
  CHECK(std::abs(a.summary.dispersion.median - b.summary.dispersion.median) < 0.01 * width);
  CHECK(std::abs(a.summary.dispersion.p16 - b.summary.dispersion.p16) < 0.01 * width);
  CHECK(std::abs(a.summary.dispersion.p84 - b.summary.dispersion.p84) < 0.01 * width);
}

TEST_CASE("identical values: the sampler starts at the grid's scale and finds the grid's sigma_x", "[population]") {
  // A sample variance of 0 once started every walker at sigma_x = 0 with one <x>, where none
  // could move: sigma_x 0 [0, 0] at acceptance 0 beside the grid's 10 [2.6, 39].
  const Measurements m{{100, 100, 100}, {10, 10, 10}};
  for (auto prior : {DispersionPrior::flat, DispersionPrior::jeffreys}) {
    const auto [g, s] = fit_both(m, prior, 40000);
    std::printf("identical values (%s): grid sigma_x %.3g [%.3g, %.3g], sampler %.3g [%.3g, %.3g]; grid <x> %.4g [%.4g, "
                "%.4g], sampler %.4g [%.4g, %.4g]; acceptance %.2f, tau %.1f/%.1f, n_eff %.0f\n",
                prior_name(prior), g.summary.dispersion.median, g.summary.dispersion.p16, g.summary.dispersion.p84,
                s.summary.dispersion.median, s.summary.dispersion.p16, s.summary.dispersion.p84, g.summary.mean.median,
                g.summary.mean.p16, g.summary.mean.p84, s.summary.mean.median, s.summary.mean.p16, s.summary.mean.p84,
                s.acceptance, s.tau_mean, s.tau_dispersion, s.effective_samples);
    CHECK(s.acceptance > 0.2);
    CHECK(s.long_enough);
    // As for 3 streams above: 4 Monte Carlo errors of each quantile, from the 16-84
    // half-widths on its side (the marginals are skewed) and the effective sample size.
    for (const auto& [sampled, exact] : {std::pair{s.summary.mean, g.summary.mean}, std::pair{s.summary.dispersion, g.summary.dispersion}}) {
      const double lower = exact.median - exact.p16, upper = exact.p84 - exact.median;
      CHECK(lower > 0);
      CHECK(std::abs(sampled.median - exact.median) < 4 * quantile_error(0.5, 0.5 * (lower + upper), s.effective_samples));
      CHECK(std::abs(sampled.p16 - exact.p16) < 4 * quantile_error(0.16, lower, s.effective_samples));
      CHECK(std::abs(sampled.p84 - exact.p84) < 4 * quantile_error(0.84, upper, s.effective_samples));
    }
  }
}

TEST_CASE("a start without a scale falls back to the errors' scale, never to zero", "[population]") {
  // No estimate at all (every quantile 0): the walkers start at the values' mean and at
  // sigma_x ~ rms delta, and still reach the grid's answer.
  const Measurements m{{100, 100, 100}, {10, 10, 10}};
  GridOptions go;
  const auto g = posterior_grid(m, go);
  SamplerOptions so;
  so.steps = 40000;
  const auto s = sample_posterior(m, so, PosteriorSummary{});
  CHECK(s.acceptance > 0.2);
  const auto& exact = g.summary.dispersion;
  const double lower = exact.median - exact.p16, upper = exact.p84 - exact.median;
  CHECK(std::abs(s.summary.dispersion.median - exact.median) < 4 * quantile_error(0.5, 0.5 * (lower + upper), s.effective_samples));
  CHECK(std::abs(s.summary.mean.median - 100) < 4 * quantile_error(0.5, 0.5 * (g.summary.mean.p84 - g.summary.mean.p16), s.effective_samples));
}

TEST_CASE("a chain that accepts fewer than 5% of its moves is an error, not a result", "[population]") {
  const auto m = draw_population(20, 50, 5, 1, 3, 13);
  SamplerOptions so;
  so.steps = 400;
  so.stretch = 1e6;  // proposals up to 10^6 times the walkers' separation: nearly all rejected
  CHECK_THROWS_WITH(sample_posterior(m, so), Catch::Contains("acceptance") && Catch::Contains("is below 0.05"));
  // The check itself, on a healthy chain: its threshold is the option.
  so.stretch = 2;
  const double acceptance = sample_posterior(m, so).acceptance;
  CHECK(acceptance > 0.2);
  so.min_acceptance = acceptance + 0.01;
  CHECK_THROWS_WITH(sample_posterior(m, so), Catch::Contains("the walkers did not explore the posterior"));
}
