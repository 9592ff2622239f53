#include "analysis/population_sampler.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <stdexcept>

namespace gcstream::analysis {

double integrated_autocorrelation_time(const std::vector<std::vector<double>>& chains, double window_c) {
  if (chains.empty() || chains[0].size() < 2) return std::nan("");
  const std::size_t n = chains[0].size();
  std::vector<std::vector<double>> centred;
  std::vector<double> var;
  for (const auto& c : chains) {
    const double mean = std::accumulate(c.begin(), c.end(), 0.0) / n;
    std::vector<double> d(n);
    double v = 0;
    for (std::size_t t = 0; t < n; ++t) d[t] = c[t] - mean, v += d[t] * d[t];
    if (v > 0) centred.push_back(std::move(d)), var.push_back(v);
  }
  if (centred.empty()) return std::nan("");  // no walker moved
  double tau = 1;  // 1 + 2 sum_{t>=1} rho(t), summed until the window M >= c tau
  for (std::size_t lag = 1; lag < n; ++lag) {
    double rho = 0;
    for (std::size_t w = 0; w < centred.size(); ++w) {
      double s = 0;
      for (std::size_t t = 0; t + lag < n; ++t) s += centred[w][t] * centred[w][t + lag];
      rho += s / var[w];
    }
    tau += 2 * rho / centred.size();
    if (lag >= window_c * tau) break;
  }
  return tau;
}

namespace {

// Where the walkers start: centres and spreads in <x> and u = ln sigma_x.
struct Ball {
  double mu, mu_spread, u, u_spread;
};

// An interval with a finite median and p84 > p16: an estimate with a scale.
bool has_scale(const Interval& i) { return std::isfinite(i.median) && std::isfinite(i.p84 - i.p16) && i.p84 > i.p16; }

// Around the estimate's medians, spread by a tenth of its 16-84 half-widths. Where the estimate has no
// scale the data give one that is never zero: <x> at the values' mean to rms delta /
// sqrt(n), sigma_x at rms delta within a factor e^0.1.
Ball start_ball(const Measurements& m, const PosteriorSummary& s) {
  double err2 = 0;
  for (double e : m.err) err2 += e * e;
  const double rms = std::sqrt(err2 / m.size());
  Ball b{std::accumulate(m.x.begin(), m.x.end(), 0.0) / m.size(), 0.1 * rms / std::sqrt(double(m.size())), std::log(rms), 0.1};
  if (has_scale(s.mean)) b.mu = s.mean.median, b.mu_spread = 0.05 * (s.mean.p84 - s.mean.p16);
  const Interval& d = s.dispersion;
  if (has_scale(d) && d.p16 > 0 && d.median > 0) b.u = std::log(d.median), b.u_spread = 0.05 * std::log(d.p84 / d.p16);
  return b;
}

void check_acceptance(double acceptance, double minimum) {
  if (acceptance >= minimum) return;
  char text[160];
  std::snprintf(text, sizeof text,
                "ensemble sampler: acceptance %.3g after burn-in is below %.3g: the walkers did not explore the posterior",
                acceptance, minimum);
  throw std::runtime_error(text);
}

}  // namespace

SamplerResult sample_posterior(const Measurements& m, const SamplerOptions& o) {
  GridOptions go;
  go.prior = o.prior;
  go.cells = 64;  // a starting point needs no fine grid
  return sample_posterior(m, o, posterior_grid(m, go).summary);
}

SamplerResult sample_posterior(const Measurements& m, const SamplerOptions& o, const PosteriorSummary& start) {
  check_measurements(m);
  if (o.walkers < 4) throw std::invalid_argument("the ensemble sampler needs at least 4 walkers");
  if (!(o.stretch > 1)) throw std::invalid_argument("the stretch parameter a must exceed 1");
  const std::size_t burn = o.burn ? o.burn : o.steps / 4;
  if (burn + 10 > o.steps) throw std::invalid_argument("too few steps after burn-in");
  constexpr int dim = 2;

  // Target in (mu, u = ln sigma_x): the posterior times the Jacobian d sigma / d u = sigma.
  auto target = [&](double mu, double u) {
    const double s = std::exp(u);
    return log_posterior(m, mu, s, o.prior) + u;
  };

  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform;
  const Ball ball = start_ball(m, start);
  const std::size_t nw = o.walkers;
  std::vector<double> mu(nw), u(nw), lp(nw);
  for (std::size_t k = 0; k < nw; ++k) {
    mu[k] = ball.mu + ball.mu_spread * normal(rng);
    u[k] = ball.u + ball.u_spread * normal(rng);
    lp[k] = target(mu[k], u[k]);
  }

  const std::size_t kept = o.steps - burn;
  std::vector<std::vector<double>> chain_mu(nw, std::vector<double>(kept)), chain_s(nw, std::vector<double>(kept));
  std::size_t accepted = 0;
  const double a = o.stretch;
  for (std::size_t step = 0; step < o.steps; ++step) {
    for (std::size_t k = 0; k < nw; ++k) {
      std::size_t j = static_cast<std::size_t>(uniform(rng) * (nw - 1));
      if (j >= k) ++j;
      const double r = (a - 1) * uniform(rng) + 1;
      const double z = r * r / a;
      const double ymu = mu[j] + z * (mu[k] - mu[j]), yu = u[j] + z * (u[k] - u[j]);
      const double ly = target(ymu, yu);
      const double log_ratio = (dim - 1) * std::log(z) + ly - lp[k];
      if (std::isfinite(ly) && std::log(uniform(rng)) < log_ratio) {
        mu[k] = ymu, u[k] = yu, lp[k] = ly;
        if (step >= burn) ++accepted;
      }
      if (step >= burn) chain_mu[k][step - burn] = mu[k], chain_s[k][step - burn] = std::exp(u[k]);
    }
  }

  SamplerResult r;
  r.steps_kept = kept;
  r.acceptance = double(accepted) / (nw * kept);
  check_acceptance(r.acceptance, o.min_acceptance);
  // The autocorrelation sum costs steps x window x walkers: on long chains estimate it on
  // every k-th step (at most 5000) and scale back by k, which overestimates tau only when
  // tau < k (then the chain is hundreds of tau long anyway).
  const std::size_t k = (kept + 4999) / 5000;
  auto every_kth = [k](const std::vector<std::vector<double>>& chains) {
    if (k == 1) return chains;
    std::vector<std::vector<double>> out;
    for (const auto& c : chains) {
      out.emplace_back();
      for (std::size_t t = 0; t < c.size(); t += k) out.back().push_back(c[t]);
    }
    return out;
  };
  r.tau_mean = k * integrated_autocorrelation_time(every_kth(chain_mu));
  r.tau_dispersion = k * integrated_autocorrelation_time(every_kth(chain_s));
  const double tau = std::max(r.tau_mean, r.tau_dispersion);
  r.long_enough = std::isfinite(tau) && kept >= 50 * tau;
  r.effective_samples = std::isfinite(tau) ? nw * kept / tau : 0;

  std::vector<double> all_mu, all_s;
  all_mu.reserve(nw * kept), all_s.reserve(nw * kept);
  for (std::size_t k = 0; k < nw; ++k) {
    all_mu.insert(all_mu.end(), chain_mu[k].begin(), chain_mu[k].end());
    all_s.insert(all_s.end(), chain_s[k].begin(), chain_s[k].end());
  }
  // Thinned output: evenly spaced over the (step, walker) sequence.
  const std::size_t total = nw * kept, keep = std::min(total, o.max_samples);
  for (std::size_t i = 0; i < keep; ++i) {
    const std::size_t idx = i * total / keep;
    r.mean_samples.push_back(chain_mu[idx % nw][idx / nw]);
    r.dispersion_samples.push_back(chain_s[idx % nw][idx / nw]);
  }
  r.summary.mean = sample_interval(std::move(all_mu));
  r.summary.dispersion = sample_interval(std::move(all_s));
  return r;
}

}  // namespace gcstream::analysis
