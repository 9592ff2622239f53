#include "analysis/population.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace gcstream::analysis {

namespace {
constexpr double kLn2Pi = 1.8378770664093453;
constexpr double kMinusInf = -std::numeric_limits<double>::infinity();
}  // namespace

const char* prior_name(DispersionPrior p) { return p == DispersionPrior::flat ? "flat" : "jeffreys"; }

DispersionPrior parse_dispersion_prior(const std::string& name) {
  if (name == "flat") return DispersionPrior::flat;
  if (name == "jeffreys") return DispersionPrior::jeffreys;
  throw std::invalid_argument("unknown dispersion prior '" + name + "' (flat or jeffreys)");
}

void check_measurements(const Measurements& m) {
  if (m.x.size() != m.err.size()) throw std::invalid_argument("values and uncertainties differ in number");
  if (m.size() < 3)
    throw std::invalid_argument(std::to_string(m.size()) +
                                " streams; eq. 1 needs at least 3 for a proper posterior of <x> and sigma_x");
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (!std::isfinite(m.x[i])) throw std::invalid_argument("value " + std::to_string(i + 1) + " is not finite");
    if (!std::isfinite(m.err[i]) || m.err[i] <= 0)
      throw std::invalid_argument("uncertainty " + std::to_string(i + 1) + " is not a positive number");
  }
}

double eq1_log_likelihood(const Measurements& m, double mean, double dispersion) {
  double lnl = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const double s2 = dispersion * dispersion + m.err[i] * m.err[i];
    const double d = m.x[i] - mean;
    lnl -= 0.5 * (kLn2Pi + std::log(s2) + d * d / s2);
  }
  return lnl;
}

double log_dispersion_prior(const Measurements& m, double dispersion, DispersionPrior prior) {
  if (!(dispersion > 0)) return kMinusInf;
  if (prior == DispersionPrior::flat) return 0;
  double sum = 0;  // Fisher information of sigma_x: sum_i 2 sigma^2 / s_i^4
  for (double e : m.err) {
    const double s2 = dispersion * dispersion + e * e;
    sum += 1 / (s2 * s2);
  }
  return std::log(dispersion) + 0.5 * std::log(2 * sum);
}

double log_posterior(const Measurements& m, double mean, double dispersion, DispersionPrior prior) {
  const double lp = log_dispersion_prior(m, dispersion, prior);
  return std::isfinite(lp) ? lp + eq1_log_likelihood(m, mean, dispersion) : kMinusInf;
}

double sample_quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double pos = q * (sorted.size() - 1);
  const std::size_t k = static_cast<std::size_t>(pos);
  if (k + 1 >= sorted.size()) return sorted.back();
  return sorted[k] + (pos - k) * (sorted[k + 1] - sorted[k]);
}

Interval sample_interval(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return {sample_quantile(values, 0.5), sample_quantile(values, 0.16), sample_quantile(values, 0.84)};
}

namespace {

struct Box {
  double t_lo, t_hi, u_lo, u_hi;
};

// The (t, u) coordinates of population.h: <x> = centre + t scale(u), sigma_x = e^u.
struct Coordinates {
  double centre, err2;  // mean of the values, mean of delta_i^2
  double scale(double u) const { return std::sqrt(std::exp(2 * u) + err2); }
};

// ln p(t, u) = ln p(<x>, sigma_x) + ln |Jacobian| at the cell centres, index i * n + j
// (i along t, j along u).
std::vector<double> evaluate(const Measurements& m, const Coordinates& c, const Box& b, std::size_t n,
                             DispersionPrior prior) {
  std::vector<double> lp(n * n);
  const double dt = (b.t_hi - b.t_lo) / n, du = (b.u_hi - b.u_lo) / n;
  for (std::size_t j = 0; j < n; ++j) {
    const double u = b.u_lo + (j + 0.5) * du, scale = c.scale(u), jacobian = std::log(scale) + u;
    for (std::size_t i = 0; i < n; ++i)
      lp[i * n + j] = log_posterior(m, c.centre + (b.t_lo + (i + 0.5) * dt) * scale, std::exp(u), prior) + jacobian;
  }
  return lp;
}

// Quantile of a distribution given as masses of equal cells over [lo, hi], uniform within a cell.
double cell_quantile(const std::vector<double>& mass, double lo, double hi, double q) {
  const double w = (hi - lo) / mass.size();
  double cum = 0;
  for (std::size_t k = 0; k < mass.size(); ++k) {
    if (cum + mass[k] >= q && mass[k] > 0) return lo + (k + (q - cum) / mass[k]) * w;
    cum += mass[k];
  }
  return hi;
}

// Quantiles of a mixture of uniform distributions (mass w on [a, b]): its CDF is piecewise
// linear between the sorted interval ends, so one sweep finds each quantile exactly.
std::vector<double> mixture_quantiles(const std::vector<std::array<double, 3>>& pieces, const std::vector<double>& qs) {
  std::vector<std::pair<double, double>> events;  // (position, change of the density)
  for (const auto& [a, b, w] : pieces) {
    events.push_back({a, w / (b - a)});
    events.push_back({b, -w / (b - a)});
  }
  std::sort(events.begin(), events.end());
  std::vector<double> out;
  std::size_t next = 0;
  double cdf = 0, density = 0;
  for (std::size_t e = 0; e + 1 < events.size() && next < qs.size(); ++e) {
    density += events[e].second;
    const double step = density * (events[e + 1].first - events[e].first);
    while (next < qs.size() && cdf + step >= qs[next] && density > 0)
      out.push_back(events[e].first + (qs[next] - cdf) / density), ++next;
    cdf += step;
  }
  while (out.size() < qs.size()) out.push_back(events.back().first);
  return out;
}

}  // namespace

PosteriorGrid posterior_grid(const Measurements& m, const GridOptions& o) {
  check_measurements(m);
  Coordinates c{std::accumulate(m.x.begin(), m.x.end(), 0.0) / m.size(), 0.0};
  double var = 0;
  for (std::size_t i = 0; i < m.size(); ++i) var += (m.x[i] - c.centre) * (m.x[i] - c.centre), c.err2 += m.err[i] * m.err[i];
  c.err2 /= m.size();
  const double spread = std::sqrt(var / (m.size() - 1) + c.err2);
  Box box{-3.0, 3.0, std::log(1e-2 * spread), std::log(10 * spread)};

  const std::size_t coarse = 64;
  bool fine = false;
  std::vector<double> lp;
  int round = 0;
  for (;; ++round) {
    if (round > o.max_refinements) throw std::runtime_error("posterior grid did not settle; the posterior may be improper");
    const std::size_t n = fine ? o.cells : coarse;
    lp = evaluate(m, c, box, n, o.prior);
    const double top = *std::max_element(lp.begin(), lp.end());
    if (!std::isfinite(top)) throw std::runtime_error("posterior is zero everywhere on the grid");
    std::size_t i0 = n, i1 = 0, j0 = n, j1 = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        if (lp[i * n + j] > top - o.log_threshold) {
          i0 = std::min(i0, i), i1 = std::max(i1, i), j0 = std::min(j0, j), j1 = std::max(j1, j);
        }
    const double dt = (box.t_hi - box.t_lo) / n, du = (box.u_hi - box.u_lo) / n;
    const double range_t = box.t_hi - box.t_lo, range_u = box.u_hi - box.u_lo;
    // The region reaches an edge: widen the grid that way.
    bool widened = false;
    if (i0 == 0) box.t_lo -= range_t, widened = true;
    if (i1 == n - 1) box.t_hi += range_t, widened = true;
    if (j0 == 0) box.u_lo -= range_u, widened = true;
    if (j1 == n - 1) box.u_hi += range_u, widened = true;
    if (widened) continue;
    // Otherwise shrink to the region plus a cell on each side.
    const Box tight{box.t_lo + (i0 - 1.0) * dt, box.t_lo + (i1 + 2.0) * dt, box.u_lo + (j0 - 1.0) * du,
                    box.u_lo + (j1 + 2.0) * du};
    const bool fills = (tight.t_hi - tight.t_lo) > 0.5 * range_t && (tight.u_hi - tight.u_lo) > 0.5 * range_u;
    if (fine && fills) break;
    if (!fine && fills) fine = true;
    if (!fills) box = tight;
  }

  PosteriorGrid g;
  g.t_lo = box.t_lo, g.t_hi = box.t_hi, g.u_lo = box.u_lo, g.u_hi = box.u_hi;
  g.cells = o.cells;
  g.refinements = round;
  const std::size_t n = o.cells;
  const double top = *std::max_element(lp.begin(), lp.end());
  const double dt = (box.t_hi - box.t_lo) / n, du = (box.u_hi - box.u_lo) / n;
  g.u_marginal.assign(n, 0.0);
  std::vector<std::array<double, 3>> pieces;  // each cell's <x>-interval and mass
  double total = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const double scale = c.scale(box.u_lo + (j + 0.5) * du);
    for (std::size_t i = 0; i < n; ++i) {
      const double w = std::exp(lp[i * n + j] - top);
      g.u_marginal[j] += w, total += w;
      if (w > 1e-14)
        pieces.push_back({c.centre + (box.t_lo + i * dt) * scale, c.centre + (box.t_lo + (i + 1) * dt) * scale, w});
    }
  }
  for (auto& v : g.u_marginal) v /= total;
  for (auto& p : pieces) p[2] /= total;
  const auto mean_q = mixture_quantiles(pieces, {0.16, 0.5, 0.84});
  g.summary.mean = {mean_q[1], mean_q[0], mean_q[2]};
  auto sigma = [&](double q) { return std::exp(cell_quantile(g.u_marginal, box.u_lo, box.u_hi, q)); };
  g.summary.dispersion = {sigma(0.5), sigma(0.16), sigma(0.84)};
  return g;
}

}  // namespace gcstream::analysis
