#include "ic/eddington.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "util/rng.h"

namespace gcstream::ic {
namespace {

// Linear interpolation of y(x) on an ascending grid, extrapolating from the end intervals.
double interp(const std::vector<double>& x, const std::vector<double>& y, double xv) {
  std::size_t k = std::upper_bound(x.begin(), x.end(), xv) - x.begin();
  k = std::clamp<std::size_t>(k, 1, x.size() - 1);
  const double t = (xv - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + t * (y[k] - y[k - 1]);
}

}  // namespace

ErgodicDF::ErgodicDF(Profile rho, std::vector<potential::SphericalPtr> potentials, double scale, Profile enclosed_mass,
                     Grid grid, double extent)
    : rho_(std::move(rho)), mass_(std::move(enclosed_mass)), pots_(std::move(potentials)), extent_(extent) {
  if (pots_.empty()) throw std::invalid_argument("Eddington inversion needs a potential");
  if (!(scale > 0) || grid.nodes < 100) throw std::invalid_argument("Eddington inversion needs scale > 0 and >= 100 nodes");
  const std::size_t n = grid.nodes;
  const double r_end = std::min(grid.r_max * scale, extent * (1 - 1e-9));
  const double lr0 = std::log(grid.r_min * scale), dlr = std::log(r_end / (grid.r_min * scale)) / static_cast<double>(n - 1);
  std::vector<double> r(n), ps(n), g(n);  // radius, Psi, drho/dPsi
  const double h = 1e-3;                  // step in ln r for drho/dln r
  for (std::size_t k = 0; k < n; ++k) {
    r[k] = std::exp(lr0 + dlr * static_cast<double>(k));
    ps[k] = psi(r[k]);
    const double drho_dlnr = (rho_(r[k] * std::exp(-2 * h)) - 8 * rho_(r[k] * std::exp(-h)) +
                              8 * rho_(r[k] * std::exp(h)) - rho_(r[k] * std::exp(2 * h))) /
                             (12 * h);
    double dpsi_dr = 0;
    for (const auto& p : pots_) dpsi_dr -= p->dphi_dr(r[k]);
    g[k] = drho_dlnr / r[k] / dpsi_dr;
  }
  // Tracer M(<r): closed form if given, else trapezoid in ln r with a power-law centre.
  ln_r_.resize(n);
  ln_m_.resize(n);
  double m = 0;
  for (std::size_t k = 0; k < n; ++k) {
    ln_r_[k] = std::log(r[k]);
    if (mass_) {
      m = mass_(r[k]);
    } else if (k == 0) {
      const double slope = std::log(rho_(r[0] * std::exp(dlr)) / rho_(r[0])) / dlr;
      m = 4 * M_PI * r[0] * r[0] * r[0] * rho_(r[0]) / (3 + std::max(slope, -2.99));
    } else {
      m += 0.5 * dlr * 4 * M_PI * (std::pow(r[k - 1], 3) * rho_(r[k - 1]) + std::pow(r[k], 3) * rho_(r[k]));
    }
    ln_m_[k] = std::log(m);
  }
  m_total_ = mass_ ? mass_(INFINITY) : m;
  if (!std::isfinite(m_total_) || !(m_total_ > 0)) throw std::invalid_argument("the tracer has no finite positive mass");

  // F(eps_k) = int_0^eps_k g dPsi / sqrt(eps_k - Psi): exact per interval for linear g(Psi),
  // plus the tail below the last node, where g dPsi integrates to rho(r_max).
  std::vector<double> F(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double eps = ps[k];
    double sum = rho_(r[n - 1]) / std::sqrt(eps);
    for (std::size_t j = k; j + 1 < n; ++j) {
      const double hi = ps[j], lo = ps[j + 1];  // Psi decreases outward
      const double s = (g[j] - g[j + 1]) / (hi - lo);
      const double A = g[j + 1] + s * (eps - lo);
      const double w_lo = eps - hi, w_hi = eps - lo;  // w = eps - Psi
      const double sq_lo = std::sqrt(std::max(0.0, w_lo)), sq_hi = std::sqrt(w_hi);
      sum += 2 * A * (sq_hi - sq_lo) - (2.0 / 3.0) * s * (w_hi * sq_hi - w_lo * sq_lo);
    }
    F[k] = sum;
  }
  // f = dF/deps / (sqrt 8 pi^2), by 3-point differences on the non-uniform eps grid.
  std::vector<double> f(n, 0.0);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double e0 = ps[k + 1], e1 = ps[k], e2 = ps[k - 1];  // ascending
    const double h0 = e1 - e0, h1 = e2 - e1;
    const double d = (-h1 / (h0 * (h0 + h1))) * F[k + 1] + ((h1 - h0) / (h0 * h1)) * F[k] + (h0 / (h1 * (h0 + h1))) * F[k - 1];
    f[k] = d / (std::sqrt(8.0) * M_PI * M_PI);
  }
  // Keep the positive, ascending-energy part of the table, in eps - psi_edge.
  psi_edge_ = std::isfinite(extent_) ? ps[n - 1] : 0.0;
  for (std::size_t k = n - 2; k >= 1; --k) {
    if (f[k] > 0 && ps[k] > psi_edge_ && (ln_eps_.empty() || std::log(ps[k] - psi_edge_) > ln_eps_.back())) {
      ln_eps_.push_back(std::log(ps[k] - psi_edge_));
      ln_f_.push_back(std::log(f[k]));
    }
  }
  if (ln_eps_.size() < n / 2)
    throw std::invalid_argument("this density has no positive ergodic distribution function in this potential");
  // Cumulative int_0^eps f deps for the log-log-linear f (power law per interval).
  cum_f_.assign(ln_eps_.size(), 0.0);
  {
    const double b = (ln_f_[1] - ln_f_[0]) / (ln_eps_[1] - ln_eps_[0]);  // power law below the first node
    cum_f_[0] = std::exp(ln_f_[0] + ln_eps_[0]) / (b + 1);
  }
  for (std::size_t k = 1; k < ln_eps_.size(); ++k) {
    const double b = (ln_f_[k] - ln_f_[k - 1]) / (ln_eps_[k] - ln_eps_[k - 1]);
    const double e0 = std::exp(ln_eps_[k - 1]), f0 = std::exp(ln_f_[k - 1]);
    const double x = std::exp(ln_eps_[k] - ln_eps_[k - 1]);
    cum_f_[k] = cum_f_[k - 1] + (std::fabs(b + 1) > 1e-12 ? f0 * e0 * (std::pow(x, b + 1) - 1) / (b + 1) : f0 * e0 * std::log(x));
  }
}

double ErgodicDF::psi(double r) const {
  double p = 0;
  for (const auto& pot : pots_) p -= pot->phi_r(r);
  return p;
}

double ErgodicDF::f(double eps) const {
  if (!(eps > psi_edge_)) return 0.0;
  return std::exp(interp(ln_eps_, ln_f_, std::log(eps - psi_edge_)));
}

double ErgodicDF::enclosed_mass(double r) const {
  if (mass_) return mass_(r);
  if (r <= 0) return 0.0;
  return std::exp(interp(ln_r_, ln_m_, std::log(r)));
}

double ErgodicDF::radius_enclosing(double mass) const {
  if (!(mass > 0) || !(mass <= m_total_)) throw std::invalid_argument("radius_enclosing: mass must be in (0, M]");
  if (mass == m_total_ && std::isfinite(extent_)) return extent_;
  if (!mass_) return std::exp(interp(ln_m_, ln_r_, std::log(mass)));
  // Closed-form M(<r): bisection in ln r to full precision.
  double lo = ln_r_.front() - 10, hi = ln_r_.back() + 10;
  for (int it = 0; it < 200 && hi - lo > 1e-14; ++it) {
    const double mid = 0.5 * (lo + hi);
    (mass_(std::exp(mid)) < mass ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

double ErgodicDF::cumulative_f(double eps) const {
  // In x = eps - psi_edge: the table's variable.
  const double le = std::log(eps - psi_edge_);
  std::size_t k = std::upper_bound(ln_eps_.begin(), ln_eps_.end(), le) - ln_eps_.begin();
  if (k == 0) {
    const double b = (ln_f_[1] - ln_f_[0]) / (ln_eps_[1] - ln_eps_[0]);
    return cum_f_[0] * std::exp((b + 1) * (le - ln_eps_[0]));
  }
  k = std::min(k, ln_eps_.size() - 1);
  const double b = (ln_f_[k] - ln_f_[k - 1]) / (ln_eps_[k] - ln_eps_[k - 1]);
  const double e0 = std::exp(ln_eps_[k - 1]), f0 = std::exp(ln_f_[k - 1]);
  const double x = (eps - psi_edge_) / e0;
  return cum_f_[k - 1] + (std::fabs(b + 1) > 1e-12 ? f0 * e0 * (std::pow(x, b + 1) - 1) / (b + 1) : f0 * e0 * std::log(x));
}

double ErgodicDF::draw_energy(double eps_max, double u) const {
  // Invert cumulative_f by bisection in ln eps (monotone), to 1e-13.
  if (!(eps_max > psi_edge_)) return eps_max;  // no bound orbit here (outside a finite model)
  const double target = u * cumulative_f(eps_max);
  double lo = ln_eps_.front() - 60, hi = std::log(eps_max - psi_edge_);
  for (int it = 0; it < 200 && hi - lo > 1e-13; ++it) {
    const double mid = 0.5 * (lo + hi);
    (cumulative_f(psi_edge_ + std::exp(mid)) < target ? lo : hi) = mid;
  }
  return psi_edge_ + std::exp(0.5 * (lo + hi));
}

SampledSystem sample_ergodic(const ErgodicDF& df, const SampleOptions& o) {
  if (o.n == 0) throw std::invalid_argument("sampling needs at least one particle");
  const bool finite = std::isfinite(df.extent());
  if (!(o.mass_fraction > 0 && o.mass_fraction <= (finite ? 1.0 : 0.9999)))
    throw std::invalid_argument(std::string("mass_fraction must be in (0, ") + (finite ? "1" : "0.9999") + "], got " +
                                std::to_string(o.mass_fraction));
  SampledSystem out;
  out.mass_fraction = o.mass_fraction;
  out.sampled_mass = o.mass_fraction * df.total_mass();
  out.truncation_radius = o.mass_fraction == 1 ? df.extent() : df.radius_enclosing(out.sampled_mass);
  Particles& p = out.particles;
  p.resize(o.n);
  const double m = out.sampled_mass / static_cast<double>(o.n);
  auto work = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      Rng rng(o.seed, i);
      const double r = df.radius_enclosing(out.sampled_mass * rng.uniform_open() * (1 - 1e-15));
      const double psi = df.psi(r);
      // Speed: eps from f on (0, Psi), accepted with probability sqrt(1 - eps/Psi);
      // together that is v^2 f(Psi - v^2/2) dv.
      double eps, u;
      do {
        eps = df.draw_energy(psi, rng.uniform());
        u = rng.uniform();
      } while (u * u >= 1 - eps / psi);
      const double v = std::sqrt(2 * (psi - eps));
      const double cz = 2 * rng.uniform() - 1, ph = 2 * M_PI * rng.uniform();
      const double sz = std::sqrt(std::max(0.0, 1 - cz * cz));
      const double cv = 2 * rng.uniform() - 1, pv = 2 * M_PI * rng.uniform();
      const double sv = std::sqrt(std::max(0.0, 1 - cv * cv));
      p.pos[i] = {r * sz * std::cos(ph), r * sz * std::sin(ph), r * cz};
      p.vel[i] = {v * sv * std::cos(pv), v * sv * std::sin(pv), v * cv};
      p.mass[i] = m;
      p.softening[i] = o.softening;
    }
  };
  unsigned threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, (o.n + 999) / 1000));
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back(work, o.n * t / threads, o.n * (t + 1) / threads);
  for (auto& t : pool) t.join();
  // Centre-of-mass motion removed. The centre-of-mass *position* is not shifted: with
  // far outliers (rho ~ r^-4 to hundreds of r0) it sits ~0.1 r0 from the density centre
  // for N ~ 1e4, and moving the cusp there would distort the inner profile.
  Vec3 v;
  for (std::size_t i = 0; i < o.n; ++i) v += p.vel[i];
  v *= 1.0 / static_cast<double>(o.n);
  for (std::size_t i = 0; i < o.n; ++i) p.vel[i] -= v;
  return out;
}

SampledSystem sample_component(const ErgodicDF& df, const std::string& what, double mass, double particle_mass,
                               double mass_fraction, double softening, std::uint64_t seed, std::size_t n) {
  if (!(particle_mass > 0) || particle_mass > mass)
    throw std::invalid_argument(what + ": particle_mass must be in (0, M], got " + std::to_string(particle_mass));
  if (!(softening >= 0)) throw std::invalid_argument(what + ": softening must be >= 0");
  SampleOptions o;
  o.n = n ? n : static_cast<std::size_t>(std::llround(mass_fraction * mass / particle_mass));
  o.mass_fraction = mass_fraction;
  o.softening = softening;
  o.seed = seed;
  return sample_ergodic(df, o);
}

}  // namespace gcstream::ic
