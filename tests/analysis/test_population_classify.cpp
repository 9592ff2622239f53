// Classification of a stream among fitted populations.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>

#include "analysis/population_classify.h"

using namespace gcstream::analysis;

namespace {

Population point_population(const std::string& name, double w, double w_sd, double lz, double lz_sd, double v, double v_sd) {
  Population p{name, population_kind(name), {}};
  p.statistics["w_pc"] = {w, w_sd, {}, {}};
  p.statistics["sigma_lz"] = {lz, lz_sd, {}, {}};
  p.statistics["sigma_vlos"] = {v, v_sd, {}, {}};
  return p;
}

}  // namespace

TEST_CASE("group names map to the kinds whose sums are reported", "[population]") {
  CHECK(population_kind("SCu") == "cuspy");
  CHECK(population_kind("LCu") == "cuspy");
  CHECK(population_kind("SCo") == "cored");
  CHECK(population_kind("LCo") == "cored");
  CHECK(population_kind("in_situ") == "in_situ");
  CHECK(population_kind("in-situ") == "in_situ");
  CHECK(population_kind("fiducial") == "");
}

TEST_CASE("a stream drawn from one of two separated populations is assigned to it with p > 0.95 in 95% of draws",
          "[population]") {
  // Separated by ~5 combined standard deviations per statistic (cored- and cuspy-like).
  const std::vector<Population> pops = {point_population("SCo", 260, 25, 35, 3, 2.0, 0.3),
                                        point_population("SCu", 745, 30, 110, 5, 5.5, 0.5)};
  std::mt19937_64 rng(21);
  std::normal_distribution<double> normal;
  const int draws = 400;
  int confident = 0, confident_partial = 0;
  for (int d = 0; d < draws; ++d) {
    const std::size_t truth = d % 2;
    const auto& p = pops[truth];
    Observation obs{"draw", {}};
    for (const auto& [stat, ps] : p.statistics) {
      const double err = 0.15 * ps.mean;  // 15% measurement errors
      obs.values[stat] = {ps.mean + ps.dispersion * normal(rng) + err * normal(rng), err};
    }
    const auto c = classify(obs, pops, {});
    confident += c.probability[truth] > 0.95;
    Observation w_only{"w only", {{"w_pc", obs.values["w_pc"]}}};  // one statistic is enough here too
    confident_partial += classify(w_only, pops, {}).probability[truth] > 0.95;
  }
  std::printf("two populations: right one with p > 0.95 in %.1f%% of draws (all three statistics), %.1f%% (w alone)\n",
              100.0 * confident / draws, 100.0 * confident_partial / draws);
  CHECK(confident >= 0.95 * draws);
  CHECK(confident_partial >= 0.95 * draws);
}

TEST_CASE("equal populations get equal probabilities, and the prior weights kinds", "[population]") {
  const std::vector<Population> pops = {point_population("SCo", 200, 30, 30, 5, 2, 0.5),
                                        point_population("SCu", 200, 30, 30, 5, 2, 0.5)};
  const Observation obs{"x", {{"w_pc", {230, 20}}, {"sigma_vlos", {2.4, 0.3}}}};
  const auto c = classify(obs, pops, {});
  CHECK(c.probability[0] == Approx(0.5).epsilon(1e-12));
  CHECK(c.probability[1] == Approx(0.5).epsilon(1e-12));
  CHECK(c.log_likelihood[0] == c.log_likelihood[1]);
  CHECK(c.kind_probability.at("cored") + c.kind_probability.at("cuspy") == Approx(1.0));
  ClassifyOptions o;
  o.kind_prior = {{"cored", 3.0}, {"cuspy", 1.0}};
  CHECK(classify(obs, pops, o).probability[0] == Approx(0.75).epsilon(1e-12));
  // The kind's weight is split among its populations: two cored, one cuspy, equal data.
  const std::vector<Population> three = {pops[0], point_population("LCo", 200, 30, 30, 5, 2, 0.5), pops[1]};
  const auto c3 = classify(obs, three, {});
  CHECK(c3.kind_probability.at("cored") == Approx(0.5).epsilon(1e-12));
  CHECK(c3.probability[0] == Approx(0.25).epsilon(1e-12));
}

TEST_CASE("a stream far from every population is flagged, not assigned with confidence", "[population]") {
  const std::vector<Population> pops = {point_population("in_situ", 45, 15, 9, 1, 0.7, 0.2),
                                        point_population("SCo", 260, 25, 35, 3, 2.0, 0.3)};
  const Observation far{"far", {{"w_pc", {5000, 200}}, {"sigma_lz", {900, 50}}, {"sigma_vlos", {40, 3}}}};
  const auto c = classify(far, pops, {});
  CHECK(c.far_from_all);
  for (double p : c.tail_probability) CHECK(p < 1e-10);
  for (double l : c.log_likelihood) CHECK(l < -100);
  const Observation near{"near", {{"w_pc", {250, 30}}, {"sigma_lz", {33, 4}}, {"sigma_vlos", {2.1, 0.3}}}};
  const auto cn = classify(near, pops, {});
  CHECK_FALSE(cn.far_from_all);
  CHECK(cn.tail_probability[1] > 0.1);
}

TEST_CASE("marginalising over posterior samples widens the predictive Gaussian as it should", "[population]") {
  // Mean samples ~ N(m, tau^2) at fixed dispersion s: the marginal likelihood is
  // N(x; m, sqrt(s^2 + tau^2 + e^2)).
  const double m = 100, tau = 6, s = 8, e = 5;
  Population p{"LCo", "cored", {}};
  auto& ps = p.statistics["w_pc"];
  ps.mean = m, ps.dispersion = s;
  std::mt19937_64 rng(2);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 200000; ++i) ps.mean_samples.push_back(m + tau * normal(rng)), ps.dispersion_samples.push_back(s);
  for (double x : {100.0, 115.0, 130.0}) {
    const auto c = classify({"x", {{"w_pc", {x, e}}}}, {p}, {});
    const double var = s * s + tau * tau + e * e;
    const double expect = -0.5 * (std::log(2 * M_PI * var) + (x - m) * (x - m) / var);
    CHECK(c.log_likelihood[0] == Approx(expect).margin(0.02));
  }
}

TEST_CASE("classification refuses statistics no population knows and bad uncertainties", "[population]") {
  const std::vector<Population> pops = {point_population("SCo", 260, 25, 35, 3, 2.0, 0.3)};
  CHECK_THROWS_WITH(classify({"x", {}}, pops, {}), Catch::Contains("none of the given statistics"));
  CHECK_THROWS_WITH(classify({"x", {{"w_pc", {100, -1}}}}, pops, {}), Catch::Contains("non-negative uncertainty"));
  CHECK_THROWS_WITH(classify({"x", {{"w_pc", {NAN, 1}}}}, pops, {}), Catch::Contains("finite value"));
}

TEST_CASE("a population of zero variance is refused, naming it and the statistic", "[population]") {
  // What a sampler stuck at sigma_x = 0 once wrote: with an exact measurement every
  // population had zero likelihood, reported as "the prior gives every population zero weight".
  Population stuck = point_population("flat", 100, 0, 35, 3, 2.0, 0.3);
  const std::vector<Population> pops = {point_population("SCo", 260, 25, 35, 3, 2.0, 0.3), stuck};
  const Observation exact{"x", {{"w_pc", {100, 0}}}};
  CHECK_THROWS_WITH(classify(exact, pops, {}), Catch::Contains("population 'flat'") && Catch::Contains("sigma_x of w_pc is 0"));
  CHECK_THROWS_WITH(check_population(stuck), Catch::Contains("zero variance"));
  // A zero (or NaN) among the posterior samples is refused too, by its index.
  Population sampled = point_population("SCu", 745, 30, 110, 5, 5.5, 0.5);
  sampled.statistics["sigma_lz"].mean_samples = {110, 111, 109};
  sampled.statistics["sigma_lz"].dispersion_samples = {5, 0, 4};
  CHECK_THROWS_WITH(check_population(sampled), Catch::Contains("population 'SCu'") && Catch::Contains("sigma_lz (sample 2)"));
  sampled.statistics["sigma_lz"].dispersion_samples = {5, NAN, 4};
  CHECK_THROWS_WITH(check_population(sampled), Catch::Contains("sigma_x of sigma_lz (sample 2) is nan"));
  sampled.statistics["sigma_lz"].dispersion_samples = {5, 6, 4};
  CHECK_NOTHROW(check_population(sampled));
}
