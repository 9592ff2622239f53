#include "analysis/decomposition.h"

#include <algorithm>
#include <tuple>
#include <utility>

#include "analysis/track.h"

namespace gcstream::analysis {
namespace {

constexpr double half_ln_two_pi = 0.91893853320467274;

struct Mixture {
  double mu = 0, s_narrow = 0, s_cocoon = 0, f = 0;  // f: cocoon fraction
  double ln_l = -std::numeric_limits<double>::infinity();
};

// Posterior cocoon membership of every star; returns ln L.
double expectation(const Mixture& m, const std::vector<double>& x, std::vector<double>& r) {
  // ln of each component's weighted density at x: a constant and -z^2/2.
  const double ln_a0 = std::log1p(-m.f) - std::log(m.s_narrow) - half_ln_two_pi;
  const double ln_b0 = std::log(m.f) - std::log(m.s_cocoon) - half_ln_two_pi;
  const double ia = 0.5 / (m.s_narrow * m.s_narrow), ib = 0.5 / (m.s_cocoon * m.s_cocoon);
  double ln_l = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d2 = (x[i] - m.mu) * (x[i] - m.mu);
    const double a = ln_a0 - ia * d2, b = ln_b0 - ib * d2;
    // log-sum-exp through the smaller term only: one exp and one log1p per star.
    const double e = std::exp(-std::fabs(a - b));
    r[i] = b >= a ? 1 / (1 + e) : e / (1 + e);
    ln_l += std::max(a, b) + std::log1p(e);
  }
  return ln_l;
}

// Expectation-conditional-maximisation from one start; a start that collapses a
// component (onto a few stars) gives ln L = -inf.
Mixture fit_two_gaussians(const std::vector<double>& x, Mixture m, double scale, int max_iterations) {
  const std::size_t n = x.size();
  std::vector<double> r(n);
  m.ln_l = -std::numeric_limits<double>::infinity();
  for (int it = 0; it < max_iterations; ++it) {
    const double ln_l = expectation(m, x, r);
    double sr = 0, sa = 0, sb = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double d2 = (x[i] - m.mu) * (x[i] - m.mu);
      sr += r[i], sa += (1 - r[i]) * d2, sb += r[i] * d2;
    }
    if (sr < 2 || n - sr < 2) return {};
    Mixture next = m;
    next.f = sr / n;
    next.s_narrow = std::sqrt(sa / (n - sr));
    next.s_cocoon = std::sqrt(sb / sr);
    if (!(next.s_narrow > 1e-6 * scale) || !(next.s_cocoon > 1e-6 * scale)) return {};
    double sw = 0, swx = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double w = (1 - r[i]) / (next.s_narrow * next.s_narrow) + r[i] / (next.s_cocoon * next.s_cocoon);
      sw += w, swx += w * x[i];
    }
    next.mu = swx / sw;
    const bool converged = std::fabs(next.f - m.f) < 1e-8 && std::fabs(next.s_narrow / m.s_narrow - 1) < 1e-8 &&
                           std::fabs(next.s_cocoon / m.s_cocoon - 1) < 1e-8 && std::fabs(next.mu - m.mu) < 1e-8 * scale;
    // On a flat likelihood (a Gaussian split into two alike halves) EM creeps without
    // end; a gain below 1e-8 n in ln L leaves the parameters ~0.1% (far less than their
    // errors) from the maximum even where EM converges slowly.
    const bool flat = ln_l - m.ln_l < 1e-8 * n + 1e-9;
    m = next;
    m.ln_l = ln_l;
    if (converged || flat) break;
  }
  m.ln_l = expectation(m, x, r);
  return m;
}

double plain_dispersion(const std::vector<double>& v) {
  if (v.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  double mean = 0, ss = 0;
  for (double x : v) mean += x;
  mean /= v.size();
  for (double x : v) ss += (x - mean) * (x - mean);
  return std::sqrt(ss / v.size());
}

// The two components' dispersions of v from the cocoon memberships r. The plain
// r-weighted dispersions would mix the components where they overlap (cocoon stars
// near the centre weigh mostly as narrow ones); their expectations are
//   sum_i w_ik v_i^2 = sum_j (sum_i w_ik w_ij) sigma_j^2,  w_i,narrow = 1 - r_i, w_i,cocoon = r_i,
// for velocities independent of the offset within a component, a 2x2 system solved
// for sigma_narrow^2 and sigma_cocoon^2 (NaN when singular or negative).
std::pair<double, double> unmixed_dispersions(const std::vector<double>& v, const std::vector<double>& r) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (v.size() != r.size() || v.size() < 2) return {nan, nan};
  double mean = 0;
  for (double x : v) mean += x;
  mean /= v.size();
  double a_nn = 0, a_nc = 0, a_cc = 0, m_n = 0, m_c = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double c = r[i], n = 1 - c, d2 = (v[i] - mean) * (v[i] - mean);
    a_nn += n * n, a_nc += n * c, a_cc += c * c, m_n += n * d2, m_c += c * d2;
  }
  const double det = a_nn * a_cc - a_nc * a_nc;
  if (!(det > 1e-9 * a_nn * a_cc)) return {nan, nan};
  const double var_n = (m_n * a_cc - m_c * a_nc) / det, var_c = (a_nn * m_c - a_nc * m_n) / det;
  return {var_n >= 0 ? std::sqrt(var_n) : nan, var_c >= 0 ? std::sqrt(var_c) : nan};
}

std::vector<double> strided(const std::vector<double>& v, std::size_t stride) {
  if (stride <= 1) return v;
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); i += stride) out.push_back(v[i]);
  return out;
}

Decomposition fit(const std::vector<double>& x, const std::vector<double>& lz, const std::vector<double>& vlos,
                  const DecompositionOptions& o) {
  Decomposition d;
  d.n = d.n_used = x.size();
  const double n = static_cast<double>(d.n);
  double mean = 0;
  for (double v : x) mean += v;
  mean /= n;
  double ss = 0;
  for (double v : x) ss += (v - mean) * (v - mean);
  const double s_single = std::sqrt(ss / n);
  if (!(s_single > 0)) return d;
  d.ln_l_single = -n * (half_ln_two_pi + std::log(s_single) + 0.5);

  // The narrow part from the robust scale, the cocoon from the plain one; several
  // starting fractions, 10 iterations each, the best continued to convergence.
  const double robust = std::max(robust_sigma(x), 1e-3 * s_single);
  std::vector<double> sorted = x;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  Mixture best;
  for (double f0 : {0.1, 0.3, 0.6}) {
    Mixture start;
    start.mu = sorted[sorted.size() / 2];
    start.s_narrow = 0.8 * robust;
    start.s_cocoon = std::max(3 * robust, s_single);
    start.f = f0;
    const Mixture m = fit_two_gaussians(x, start, s_single, 10);
    if (m.ln_l > best.ln_l) best = m;
  }
  // A start that has fallen below half the width ratio is a Gaussian split into two
  // alike halves, on a flat likelihood where EM creeps: it is not followed far (its
  // Delta BIC is then a lower bound, and it cannot be reported as a cocoon anyway).
  if (std::isfinite(best.ln_l)) {
    const double ratio = std::max(best.s_cocoon / best.s_narrow, best.s_narrow / best.s_cocoon);
    best = fit_two_gaussians(x, best, s_single, ratio < 0.5 * o.min_width_ratio ? 50 : o.max_iterations);
  }
  if (best.s_narrow > best.s_cocoon) std::swap(best.s_narrow, best.s_cocoon), best.f = 1 - best.f;
  const bool fitted = std::isfinite(best.ln_l);
  if (fitted) {
    d.ln_l_double = best.ln_l;
    d.delta_bic = 2 * (best.ln_l - d.ln_l_single) - 2 * std::log(n);
    d.fit_narrow_width = best.s_narrow, d.fit_cocoon_width = best.s_cocoon, d.fit_cocoon_fraction = best.f;
  }
  const bool two = fitted && d.delta_bic > o.bic_margin && best.s_cocoon >= o.min_width_ratio * best.s_narrow;
  if (two) {
    d.n_components = 2;
    d.centre = best.mu;
    std::vector<double> r(d.n);
    expectation(best, x, r);
    d.narrow = {best.s_narrow, 1 - best.f};
    d.cocoon = {best.s_cocoon, best.f};
    std::tie(d.narrow.sigma_lz, d.cocoon.sigma_lz) = unmixed_dispersions(lz, r);
    std::tie(d.narrow.sigma_vlos, d.cocoon.sigma_vlos) = unmixed_dispersions(vlos, r);
  } else {
    d.n_components = 1;
    d.centre = mean;
    d.narrow = {s_single, 1.0};
    d.narrow.sigma_lz = plain_dispersion(lz);
    d.narrow.sigma_vlos = plain_dispersion(vlos);
  }
  return d;
}

}  // namespace

Decomposition decompose_profile(const std::vector<double>& x, const std::vector<double>& lz,
                                const std::vector<double>& vlos, const DecompositionOptions& o) {
  if (x.size() < std::max<std::size_t>(o.min_stars, 8)) {
    Decomposition d;
    d.n = x.size();
    return d;
  }
  const std::size_t stride = o.max_stars > 0 ? (x.size() + o.max_stars - 1) / o.max_stars : 1;
  Decomposition d = fit(strided(x, stride), strided(lz, stride), strided(vlos, stride), o);
  d.n = x.size();
  return d;
}

}  // namespace gcstream::analysis
