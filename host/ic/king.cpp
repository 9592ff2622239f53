#include "ic/king.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "util/rng.h"

namespace gcstream::ic {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStep = 5e-4;  // RK4 step in t = ln x; errors ~ kStep^4 per unit t

void require(bool ok, const char* name, double value, const char* range) {
  if (!ok)
    throw std::invalid_argument(std::string("King model: ") + name + " = " + std::to_string(value) +
                                " is out of range; it must be " + range);
}

// exp(W) erf(sqrt W) = (2/sqrt(pi)) sum_n 2^n W^(n+1/2) / (2n+1)!!; dropping the first
// `first` terms gives rho(W) (first = 2) and d rho / dW (first = 1) with no cancellation.
double series_tail(double W, int first) {
  const double s = std::sqrt(W);
  double term = s, sum = 0;
  for (int n = 0; n < 200; ++n) {
    if (n >= first) {
      sum += term;
      if (term < 1e-17 * sum) break;
    }
    term *= 2.0 * W / (2.0 * n + 3.0);
  }
  return 2.0 / std::sqrt(kPi) * sum;
}

double shape_derivative(double W) {
  if (W <= 0) return 0;
  if (W < 2) return series_tail(W, 1);
  return std::exp(W) * std::erf(std::sqrt(W)) - 2.0 * std::sqrt(W / kPi);
}

Vec3 isotropic(Rng& rng, double r) {
  const double cos_t = 2.0 * rng.uniform() - 1.0;
  const double sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
  const double phi = 2.0 * kPi * rng.uniform();
  return {r * sin_t * std::cos(phi), r * sin_t * std::sin(phi), r * cos_t};
}

// q = v / v_esc from p(q) ~ q^2 [exp(W (1 - q^2)) - 1] on [0, 1], by rejection under the
// exact maximum (the density is unimodal in s = q^2, so a golden-section search finds it).
double speed_fraction(Rng& rng, double W) {
  if (W <= 0) return 0;
  auto h = [W](double s) { return s * std::expm1(W * (1.0 - s)); };
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = 0, b = 1, c = b - g * (b - a), d = a + g * (b - a), hc = h(c), hd = h(d);
  for (int it = 0; it < 40; ++it) {
    if (hc > hd) {
      b = d, d = c, hd = hc, c = b - g * (b - a), hc = h(c);
    } else {
      a = c, c = d, hc = hd, d = a + g * (b - a), hd = h(d);
    }
  }
  const double hmax = 1.000001 * std::max(hc, hd);  // margin for the search tolerance
  for (;;) {
    const double q = rng.uniform();
    if (rng.uniform() * hmax < h(q * q)) return q;
  }
}

}  // namespace

void KingParams::validate() const {
  require(W0 > 0 && W0 <= 15, "W0", W0, "in (0, 15]");
  require(r_t > 0 && std::isfinite(r_t), "r_t", r_t, "> 0 (kpc)");
  require(mass > 0 && std::isfinite(mass), "mass", mass, "> 0 (Msun)");
  require(particle_mass > 0 && particle_mass <= mass, "particle_mass", particle_mass, "in (0, mass] (Msun)");
  require(softening >= 0, "softening", softening, ">= 0 (kpc)");
}

double KingModel::density_shape(double W) {
  if (W <= 0) return 0;
  if (W < 2) return series_tail(W, 2);
  return std::exp(W) * std::erf(std::sqrt(W)) - std::sqrt(4.0 * W / kPi) * (1.0 + 2.0 * W / 3.0);
}

KingModel::KingModel(const KingParams& params, double G) : params_(params), G_(G) {
  params_.validate();
  if (!(G > 0)) throw std::invalid_argument("King model: G must be > 0");
  const double W0 = params_.W0, g0 = density_shape(W0);
  // Near the centre W = W0 - 1.5 x^2 + c4 x^4 + O(x^6); start where x^6 terms are ~1e-18.
  c4_ = 27.0 * shape_derivative(W0) / (40.0 * g0);
  x_min_ = 1e-3 * std::min(1.0, std::sqrt(W0));

  // Poisson in t = ln x: W'' + W' = -9 x^2 rho(W) / rho0, with ' = d/dt.
  auto rhs = [g0](double t, double W, double P) {
    return -P - 9.0 * std::exp(2.0 * t) * density_shape(W) / g0;
  };
  auto rk4 = [&rhs](double t, Node n, double h) {
    const double k1w = n.P, k1p = rhs(t, n.W, n.P);
    const double k2w = n.P + 0.5 * h * k1p, k2p = rhs(t + 0.5 * h, n.W + 0.5 * h * k1w, k2w);
    const double k3w = n.P + 0.5 * h * k2p, k3p = rhs(t + 0.5 * h, n.W + 0.5 * h * k2w, k3w);
    const double k4w = n.P + h * k3p, k4p = rhs(t + h, n.W + h * k3w, k4w);
    Node out;
    out.W = n.W + h / 6.0 * (k1w + 2 * k2w + 2 * k3w + k4w);
    out.P = n.P + h / 6.0 * (k1p + 2 * k2p + 2 * k3p + k4p);
    out.Q = rhs(t + h, out.W, out.P);
    return out;
  };

  const double x2 = x_min_ * x_min_;
  Node start{W0 - 1.5 * x2 + c4_ * x2 * x2, -3.0 * x2 + 4.0 * c4_ * x2 * x2, 0};
  start.Q = rhs(std::log(x_min_), start.W, start.P);
  t_.push_back(std::log(x_min_));
  node_.push_back(start);
  for (;;) {
    if (t_.back() > std::log(1e8)) throw std::logic_error("King model: W never reached 0");
    const Node next = rk4(t_.back(), node_.back(), kStep);
    if (next.W > 0) {
      t_.push_back(t_.front() + kStep * static_cast<double>(t_.size()));
      node_.push_back(next);
      continue;
    }
    // The edge lies in this step: find the step length s with W = 0 by bisection on a
    // single RK4 step. A very short last cell is merged into the previous one.
    auto crossing = [&](double hi) {
      double lo = 0;
      for (int it = 0; it < 80; ++it) {
        const double mid = 0.5 * (lo + hi);
        (rk4(t_.back(), node_.back(), mid).W > 0 ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    };
    double s = crossing(kStep);
    if (s < 0.25 * kStep && node_.size() > 1) {
      t_.pop_back();
      node_.pop_back();
      s = crossing(2.0 * kStep);
    }
    Node edge = rk4(t_.back(), node_.back(), s);
    edge.W = 0;
    edge.Q = -edge.P;  // rho = 0 at the edge
    t_.push_back(t_.back() + s);
    node_.push_back(edge);
    break;
  }

  // Scale: r_t = r_K x_t, and M = -sigma^2 r_t (dW/dt)(x_t) / G from Gauss's law.
  x_t_ = std::exp(t_.back());
  r_K_ = params_.r_t / x_t_;
  const double P_t = node_.back().P;
  sigma2_ = -G_ * params_.mass / (params_.r_t * P_t);
  rho0_ = 9.0 * sigma2_ / (4.0 * kPi * G_ * r_K_ * r_K_);
  rho1_ = rho0_ / g0;
  m_.resize(t_.size());
  for (std::size_t k = 0; k < t_.size(); ++k) m_[k] = std::exp(t_[k]) * node_[k].P / (x_t_ * P_t);
  m_.back() = 1.0;
  r_half_ = radius_of_mass(0.5 * params_.mass);
}

void KingModel::interpolate(double t, double& W, double& P) const {
  const std::size_t last = t_.size() - 2;
  const double f = std::floor((t - t_.front()) / kStep);
  const std::size_t k = f <= 0 ? 0 : std::min(last, static_cast<std::size_t>(f));
  const double h = t_[k + 1] - t_[k], s = (t - t_[k]) / h;
  const Node &a = node_[k], &b = node_[k + 1];
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  // Quintic Hermite basis (value, slope, curvature at each end); C2 across nodes.
  W = a.W * (1 - 10 * s3 + 15 * s4 - 6 * s5) + h * a.P * (s - 6 * s3 + 8 * s4 - 3 * s5) +
      h * h * a.Q * 0.5 * (s2 - 3 * s3 + 3 * s4 - s5) + b.W * (10 * s3 - 15 * s4 + 6 * s5) +
      h * b.P * (-4 * s3 + 7 * s4 - 3 * s5) + h * h * b.Q * 0.5 * (s3 - 2 * s4 + s5);
  P = (a.W * (-30 * s2 + 60 * s3 - 30 * s4) + b.W * (30 * s2 - 60 * s3 + 30 * s4)) / h +
      a.P * (1 - 18 * s2 + 32 * s3 - 15 * s4) + b.P * (-12 * s2 + 28 * s3 - 15 * s4) +
      h * a.Q * 0.5 * (2 * s - 9 * s2 + 12 * s3 - 5 * s4) + h * b.Q * 0.5 * (3 * s2 - 8 * s3 + 5 * s4);
}

double KingModel::W(double r) const {
  const double x = std::abs(r) / r_K_;
  if (x >= x_t_) return 0;
  if (x < x_min_) return params_.W0 - 1.5 * x * x + c4_ * x * x * x * x;
  double w, p;
  interpolate(std::log(x), w, p);
  return std::max(0.0, w);
}

double KingModel::rho(double r) const { return rho1_ * density_shape(W(r)); }

double KingModel::mass_within(double r) const {
  const double x = std::abs(r) / r_K_;
  if (x >= x_t_) return params_.mass;
  double p;
  if (x < x_min_) {
    p = -3.0 * x * x + 4.0 * c4_ * x * x * x * x;
  } else {
    double w;
    interpolate(std::log(x), w, p);
  }
  return -sigma2_ * std::abs(r) * p / G_;  // Gauss: G M(<r) / r^2 = -sigma^2 dW/dr
}

double KingModel::potential(double r) const {
  const double a = std::abs(r);
  if (a >= params_.r_t) return -G_ * params_.mass / a;
  return phi_t() - sigma2_ * W(a);
}

double KingModel::radius_of_mass(double m) const {
  const double u = m / params_.mass;
  if (u <= 0) return 0;
  if (u >= 1) return params_.r_t;
  if (u < m_.front()) return r_K_ * x_min_ * std::cbrt(u / m_.front());  // M ~ r^3 there
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(m_.begin(), m_.end(), u) - m_.begin()) - 1;
  // Bisect M(<x) / M = x P(t) / (x_t P_t) inside node cell k.
  const double norm = x_t_ * node_.back().P;
  double lo = t_[k], hi = t_[std::min(k + 1, t_.size() - 1)];
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    double w, p;
    interpolate(mid, w, p);
    (std::exp(mid) * p / norm < u ? lo : hi) = mid;
  }
  return r_K_ * std::exp(0.5 * (lo + hi));
}

double KingModel::sigma() const { return std::sqrt(sigma2_); }

double KingModel::concentration() const { return std::log10(x_t_); }

double KingModel::df(double E) const {
  const double phi_t_ = phi_t();
  if (E >= phi_t_) return 0;
  return rho1_ / std::pow(2.0 * kPi * sigma2_, 1.5) * std::expm1((phi_t_ - E) / sigma2_);
}

Particles sample(const KingModel& model, std::uint64_t seed, std::size_t n) {
  const KingParams& p = model.params();
  if (n == 0) n = static_cast<std::size_t>(std::llround(p.mass / p.particle_mass));
  if (n == 0) throw std::invalid_argument("King sample: n must be > 0");
  const double sigma2 = model.sigma() * model.sigma();
  Particles out;
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Rng rng(seed, i);
    const double r = model.radius_of_mass(p.mass * rng.uniform_open());
    const double W = model.W(r);
    const double v = speed_fraction(rng, W) * std::sqrt(2.0 * sigma2 * W);
    out.pos[i] = isotropic(rng, r);
    out.vel[i] = isotropic(rng, v);
    out.mass[i] = p.mass / static_cast<double>(n);
    out.softening[i] = p.softening;
  }
  // Remove the centre-of-mass offset and drift of the finite sample.
  Vec3 x, v;
  for (std::size_t i = 0; i < n; ++i) {
    x += out.pos[i];
    v += out.vel[i];
  }
  x *= 1.0 / static_cast<double>(n);
  v *= 1.0 / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.pos[i] -= x;
    out.vel[i] -= v;
  }
  return out;
}

}  // namespace gcstream::ic
