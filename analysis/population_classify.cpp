#include "analysis/population_classify.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace gcstream::analysis {

const std::vector<std::string>& population_statistics() {
  static const std::vector<std::string> names{"w_pc", "sigma_lz", "sigma_vlos"};
  return names;
}

std::string population_kind(const std::string& group) {
  std::string g;
  for (char c : group) g += std::isalnum(static_cast<unsigned char>(c)) ? std::tolower(static_cast<unsigned char>(c)) : '_';
  if (g == "scu" || g == "lcu" || g.rfind("cusp", 0) == 0) return "cuspy";
  if (g == "sco" || g == "lco" || g.rfind("core", 0) == 0) return "cored";
  if (g == "in_situ" || g == "insitu") return "in_situ";
  return "";
}

namespace {

void check_statistic(const std::string& where, const std::string& what, double mean, double dispersion) {
  if (!std::isfinite(mean)) throw std::invalid_argument(where + ": <x> of " + what + " is not finite");
  if (std::isfinite(dispersion) && dispersion > 0) return;
  char value[32];
  std::snprintf(value, sizeof value, "%g", dispersion);
  throw std::invalid_argument(where + ": sigma_x of " + what + " is " + value +
                              "; a population of zero variance cannot be compared with (refit it)");
}

}  // namespace

void check_population(const Population& p) {
  const std::string where = "population '" + p.name + "'";
  for (const auto& [stat, s] : p.statistics) {
    check_statistic(where, stat, s.mean, s.dispersion);
    if (s.mean_samples.size() != s.dispersion_samples.size())
      throw std::invalid_argument(where + ": samples of " + stat + "'s mean and dispersion differ in number");
    for (std::size_t i = 0; i < s.mean_samples.size(); ++i)
      check_statistic(where, stat + " (sample " + std::to_string(i + 1) + ")", s.mean_samples[i], s.dispersion_samples[i]);
  }
}

namespace {

constexpr double kLn2Pi = 1.8378770664093453;

// P(chi^2_k >= c) for k = 1, 2, 3 degrees of freedom (closed forms).
double chi2_tail(double c, std::size_t k) {
  switch (k) {
    case 1: return std::erfc(std::sqrt(c / 2));
    case 2: return std::exp(-c / 2);
    default: return std::erfc(std::sqrt(c / 2)) + std::sqrt(2 * c / M_PI) * std::exp(-c / 2);
  }
}

double log_mean_exp(const std::vector<double>& v) {
  const double top = *std::max_element(v.begin(), v.end());
  if (!std::isfinite(top)) return top;
  double s = 0;
  for (double x : v) s += std::exp(x - top);
  return top + std::log(s / v.size());
}

// Sample m of a statistic (its medians when it has no samples).
std::pair<double, double> draw(const PopulationStatistic& p, std::size_t m) {
  if (p.mean_samples.empty()) return {p.mean, p.dispersion};
  const std::size_t i = m % p.mean_samples.size();
  return {p.mean_samples[i], p.dispersion_samples[i]};
}

double log_normal(double x, double mean, double var) {
  return -0.5 * (kLn2Pi + std::log(var) + (x - mean) * (x - mean) / var);
}

}  // namespace

Classification classify(const Observation& obs, const std::vector<Population>& pops, const ClassifyOptions& o) {
  if (pops.empty()) throw std::invalid_argument("no populations to compare with");
  for (const auto& p : pops) check_population(p);
  Classification c;
  for (const auto& [name, meas] : obs.values) {
    if (!std::isfinite(meas.value) || !std::isfinite(meas.err) || meas.err < 0)
      throw std::invalid_argument(obs.name + ": " + name + " needs a finite value and a non-negative uncertainty");
    const bool everywhere =
        std::all_of(pops.begin(), pops.end(), [&](const Population& p) { return p.statistics.count(name) > 0; });
    if (everywhere) c.statistics_used.push_back(name);
  }
  if (c.statistics_used.empty())
    throw std::invalid_argument(obs.name + ": none of the given statistics is known to every population");

  std::map<std::string, double> kind_count;
  for (const auto& p : pops) kind_count[p.kind] += 1;
  std::vector<double> log_post(pops.size());
  for (std::size_t k = 0; k < pops.size(); ++k) {
    const auto& pop = pops[k];
    double lnl = 0;
    std::size_t draws = 1;
    for (const auto& s : c.statistics_used) {
      const auto& ps = pop.statistics.at(s);
      const auto& x = obs.values.at(s);
      std::vector<double> terms;
      const std::size_t n = std::max<std::size_t>(1, ps.mean_samples.size());
      for (std::size_t m = 0; m < n; ++m) {
        const auto [mu, sd] = draw(ps, m);
        terms.push_back(log_normal(x.value, mu, sd * sd + x.err * x.err));
      }
      lnl += log_mean_exp(terms);
      draws = std::max(draws, n);
    }
    // Predictive tail probability, averaged over joint draws (sample m of every statistic).
    draws = std::min<std::size_t>(draws, 4000);
    double tail = 0;
    for (std::size_t m = 0; m < draws; ++m) {
      double chi2 = 0;
      for (const auto& s : c.statistics_used) {
        const auto [mu, sd] = draw(pop.statistics.at(s), m);
        const auto& x = obs.values.at(s);
        chi2 += (x.value - mu) * (x.value - mu) / (sd * sd + x.err * x.err);
      }
      tail += chi2_tail(chi2, c.statistics_used.size());
    }
    c.log_likelihood.push_back(lnl);
    c.tail_probability.push_back(tail / draws);
    const std::string kind_key = pop.kind.empty() ? "other" : pop.kind;
    const auto it = o.kind_prior.find(kind_key);
    const double weight = it == o.kind_prior.end() ? 1.0 : it->second;
    log_post[k] = (weight > 0 ? std::log(weight / kind_count[pop.kind]) : -std::numeric_limits<double>::infinity()) + lnl;
  }
  const double top = *std::max_element(log_post.begin(), log_post.end());
  if (!std::isfinite(top)) throw std::invalid_argument("the prior gives every population zero weight");
  double total = 0;
  for (double lp : log_post) total += std::exp(lp - top);
  for (const std::string kind : {"in_situ", "cored", "cuspy"}) c.kind_probability[kind] = 0;
  for (std::size_t k = 0; k < pops.size(); ++k) {
    c.probability.push_back(std::exp(log_post[k] - top) / total);
    if (!pops[k].kind.empty()) c.kind_probability[pops[k].kind] += c.probability.back();
  }
  c.best = std::max_element(c.probability.begin(), c.probability.end()) - c.probability.begin();
  c.far_from_all = *std::max_element(c.tail_probability.begin(), c.tail_probability.end()) < o.far_p;
  return c;
}

}  // namespace gcstream::analysis
