#include "analysis/population.h"

#include <algorithm>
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
  double m_lo, m_hi, d_lo, d_hi;
};

// ln p at the cell centres, index i * n + j (i along <x>, j along sigma_x).
std::vector<double> evaluate(const Measurements& m, const Box& b, std::size_t n, DispersionPrior prior) {
  std::vector<double> lp(n * n);
  const double dm = (b.m_hi - b.m_lo) / n, dd = (b.d_hi - b.d_lo) / n;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      lp[i * n + j] = log_posterior(m, b.m_lo + (i + 0.5) * dm, b.d_lo + (j + 0.5) * dd, prior);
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

Interval cell_interval(const std::vector<double>& mass, double lo, double hi) {
  return {cell_quantile(mass, lo, hi, 0.5), cell_quantile(mass, lo, hi, 0.16), cell_quantile(mass, lo, hi, 0.84)};
}

}  // namespace

PosteriorGrid posterior_grid(const Measurements& m, const GridOptions& o) {
  check_measurements(m);
  const auto [xmin, xmax] = std::minmax_element(m.x.begin(), m.x.end());
  const double emax = *std::max_element(m.err.begin(), m.err.end());
  const double mu = std::accumulate(m.x.begin(), m.x.end(), 0.0) / m.size();
  double var = 0;
  for (double x : m.x) var += (x - mu) * (x - mu);
  const double spread = std::sqrt(var / (m.size() - 1)) + emax;
  Box box{*xmin - emax, *xmax + emax, 0.0, 2 * spread};

  const std::size_t coarse = 64;
  bool fine = false;
  std::vector<double> lp;
  int round = 0;
  for (;; ++round) {
    if (round > o.max_refinements) throw std::runtime_error("posterior grid did not settle; the posterior may be improper");
    const std::size_t n = fine ? o.cells : coarse;
    lp = evaluate(m, box, n, o.prior);
    const double top = *std::max_element(lp.begin(), lp.end());
    if (!std::isfinite(top)) throw std::runtime_error("posterior is zero everywhere on the grid");
    std::size_t i0 = n, i1 = 0, j0 = n, j1 = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        if (lp[i * n + j] > top - o.log_threshold) {
          i0 = std::min(i0, i), i1 = std::max(i1, i), j0 = std::min(j0, j), j1 = std::max(j1, j);
        }
    const double dm = (box.m_hi - box.m_lo) / n, dd = (box.d_hi - box.d_lo) / n;
    const double range_m = box.m_hi - box.m_lo, range_d = box.d_hi - box.d_lo;
    // The region reaches an edge that can move: widen the grid that way.
    bool widened = false;
    if (i0 == 0) box.m_lo -= range_m, widened = true;
    if (i1 == n - 1) box.m_hi += range_m, widened = true;
    if (j1 == n - 1) box.d_hi += range_d, widened = true;
    if (j0 == 0 && box.d_lo > 0) box.d_lo = std::max(0.0, box.d_lo - range_d), widened = true;
    if (widened) continue;
    // Otherwise shrink to the region plus a cell on each side.
    Box tight{box.m_lo + (i0 - 1.0) * dm, box.m_lo + (i1 + 2.0) * dm, j0 == 0 ? box.d_lo : box.d_lo + (j0 - 1.0) * dd,
              box.d_lo + (j1 + 2.0) * dd};
    const bool fills = (tight.m_hi - tight.m_lo) > 0.5 * range_m && (tight.d_hi - tight.d_lo) > 0.5 * range_d;
    if (fine && fills) break;
    if (!fine && fills) fine = true;
    box = fills ? box : tight;
  }

  PosteriorGrid g;
  g.mean_lo = box.m_lo, g.mean_hi = box.m_hi, g.disp_lo = box.d_lo, g.disp_hi = box.d_hi;
  g.cells = o.cells;
  g.refinements = round;
  const std::size_t n = o.cells;
  const double top = *std::max_element(lp.begin(), lp.end());
  g.mean_marginal.assign(n, 0.0);
  g.disp_marginal.assign(n, 0.0);
  double total = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const double w = std::exp(lp[i * n + j] - top);
      g.mean_marginal[i] += w, g.disp_marginal[j] += w, total += w;
    }
  for (auto& v : g.mean_marginal) v /= total;
  for (auto& v : g.disp_marginal) v /= total;
  g.summary.mean = cell_interval(g.mean_marginal, g.mean_lo, g.mean_hi);
  g.summary.dispersion = cell_interval(g.disp_marginal, g.disp_lo, g.disp_hi);
  return g;
}

}  // namespace gcstream::analysis
