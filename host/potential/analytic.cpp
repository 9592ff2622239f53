#include "potential/analytic.h"

#include <charconv>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace gcstream::potential {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Shortest text that reads back as v, with a compact exponent: 1e8, 2.5e-3, 0.75.
std::string fmt(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, res.ptr);
  const auto e = s.find('e');
  if (e != std::string::npos) {
    std::string mant = s.substr(0, e), expo = s.substr(e + 1);
    const bool neg = expo[0] == '-';
    if (expo[0] == '+' || expo[0] == '-') expo.erase(0, 1);
    expo.erase(0, expo.find_first_not_of('0'));
    s = mant + "e" + (neg ? "-" : "") + expo;
  }
  return s;
}

void require_positive(const char* model, const char* param, double v) {
  if (!(v > 0 && std::isfinite(v))) {
    throw std::invalid_argument(std::string(model) + ": " + param + " must be positive and finite, got " + fmt(v));
  }
}

// "Model(p1=v1, p2=v2)", with G shown only where it is not the engine's units::G.
std::string make_name(const char* model, std::initializer_list<std::pair<const char*, double>> params, double G) {
  std::string s = std::string(model) + "(";
  bool first = true;
  for (const auto& [key, value] : params) {
    s += (first ? "" : ", ") + std::string(key) + "=" + fmt(value);
    first = false;
  }
  if (G != units::G) s += ", G=" + fmt(G);
  return s + ")";
}

}  // namespace

// ---- PointMass ---------------------------------------------------------------------

PointMass::PointMass(double M, double G) : M_(M), G_(G) {
  require_positive("PointMass", "M", M);
  require_positive("PointMass", "G", G);
}
std::string PointMass::name() const { return make_name("PointMass", {{"M", M_}}, G_); }
double PointMass::density_r(double r) const { return r == 0 ? kInf : 0.0; }

// ---- ScaledSphere ------------------------------------------------------------------

ScaledSphere::ScaledSphere(Keys keys, double M, double a, double G) : M_(M), a_(a), G_(G), keys_(keys) {
  require_positive(keys.model, keys.mass, M);
  require_positive(keys.model, keys.radius, a);
  require_positive(keys.model, "G", G);
}
std::string ScaledSphere::name() const {
  if (extra_.first) return make_name(keys_.model, {{keys_.mass, M_}, {keys_.radius, a_}, extra_}, G_);
  return make_name(keys_.model, {{keys_.mass, M_}, {keys_.radius, a_}}, G_);
}

// ---- Plummer -----------------------------------------------------------------------

double Plummer::dphi_dr(double r) const {
  if (std::isinf(r)) return 0.0;
  const double s = std::hypot(r, a_);
  return G_ * M_ * r / (s * s * s);
}
double Plummer::density_r(double r) const {
  const double q = r / a_, t = 1 + q * q;
  return 3 * M_ / (4 * kPi * a_ * a_ * a_) / (t * t * std::sqrt(t));
}
double Plummer::enclosed_mass(double r) const {
  // M (r/s)^3 written with a/r, so that r = 0 gives 0 and r = inf gives M.
  const double q = a_ / r, t = 1 + q * q;
  return M_ / (t * std::sqrt(t));
}

// ---- Hernquist ---------------------------------------------------------------------

double Hernquist::density_r(double r) const {
  const double t = r + a_;
  return M_ * a_ / (2 * kPi * r * t * t * t);
}
double Hernquist::enclosed_mass(double r) const {
  const double t = 1 + a_ / r;  // M r^2/(r+a)^2, finite at r = 0 and r = inf
  return M_ / (t * t);
}

// ---- Dehnen ------------------------------------------------------------------------
// With u = r/(r+r0) = 1/(1 + r0/r) every quantity is a power of u times a power of
// (r + r0), which has no cancellation. The potential needs 1 - u^p with p = 2-gamma,
// which cancels as u -> 1; with L = -ln u = log1p(r0/r),
//   (1 - u^p)/p = L * expm1(-p L)/(-p L),
// whose factor expm1(z)/z is accurate for every z, also as p -> 0 (the Jaffe log).

Dehnen::Dehnen(double M, double r0, double gamma, double G) : ScaledSphere({"Dehnen", "M", "r0"}, M, r0, G), gamma_(gamma) {
  if (!(gamma >= 0 && gamma < 3)) {
    throw std::invalid_argument("Dehnen: gamma must be in [0, 3), got " + fmt(gamma));
  }
  show_also("gamma", gamma);
}
double Dehnen::phi_r(double r) const {
  const double L = std::log1p(a_ / r);
  if (std::isinf(L)) return gamma_ < 2 ? -G_ * M_ / ((2 - gamma_) * a_) : -kInf;  // r = 0
  const double z = (gamma_ - 2) * L;
  const double e = z == 0 ? 1.0 : std::expm1(z) / z;
  return -G_ * M_ / a_ * L * e;
}
double Dehnen::dphi_dr(double r) const {
  // G M(<r)/r^2 = G M u^(1-gamma)/(r+r0)^2: 0, G M/r0^2 or inf at r = 0 (gamma <, =, > 1).
  const double u = 1 / (1 + a_ / r), t = r + a_;
  return G_ * M_ * std::pow(u, 1 - gamma_) / (t * t);
}
double Dehnen::density_r(double r) const {
  // (3-gamma) M r0/(4 pi) u^-gamma/(r+r0)^4.
  const double u = 1 / (1 + a_ / r), t = r + a_, t2 = t * t;
  return (3 - gamma_) * M_ * a_ / (4 * kPi) * std::pow(u, -gamma_) / (t2 * t2);
}
double Dehnen::half_mass_radius() const {
  // u^(3-gamma) = 1/2  ->  r = r0 u/(1-u) = r0 / (2^(1/(3-gamma)) - 1).
  return a_ / std::expm1(std::log(2.0) / (3 - gamma_));
}

// ---- NFW ---------------------------------------------------------------------------
// M(<r)/M_s = ln(1+x) - x/(1+x) cancels as x -> 0. With y = x/(1+x) it is
// -ln(1-y) - y = sum_{k>=2} y^k/k, a series of positive terms, used for y < 1/4 (30
// terms at most); above that the direct form loses under 3 bits.

namespace {
// (-ln(1-y) - y)/y^2 = 1/2 + y/3 + y^2/4 + ..., for 0 <= y < 1/4.
double nfw_series(double y) {
  double sum = 0, p = 1;
  for (int k = 2; p > 1e-18; ++k, p *= y) sum += p / k;
  return sum;
}
constexpr double kSeriesMax = 0.25;
}  // namespace

double NFW::rho_s() const { return M_ / (4 * kPi * a_ * a_ * a_); }
double NFW::phi_r(double r) const {
  const double x = r / a_;
  if (x == 0) return -G_ * M_ / a_;
  if (std::isinf(x)) return 0.0;
  return -G_ * M_ / a_ * (std::log1p(x) / x);
}
double NFW::dphi_dr(double r) const {
  if (std::isinf(r)) return 0.0;
  const double y = 1 / (1 + a_ / r);
  if (y < kSeriesMax) {
    const double t = r + a_;  // M(<r)/r^2 = M_s g(y) y^2/r^2 = M_s g(y)/(r+r_s)^2
    return G_ * M_ * nfw_series(y) / (t * t);
  }
  return G_ * M_ * (std::log1p(r / a_) - y) / (r * r);
}
double NFW::density_r(double r) const {
  const double t = r + a_;  // rho_s/(x(1+x)^2) = M_s/(4 pi r (r+r_s)^2)
  return M_ / (4 * kPi * r * t * t);
}
double NFW::enclosed_mass(double r) const {
  const double y = 1 / (1 + a_ / r);
  if (y < kSeriesMax) return M_ * y * y * nfw_series(y);
  return M_ * (std::log1p(r / a_) - y);
}

// ---- Miyamoto-Nagai ----------------------------------------------------------------

MiyamotoNagai::MiyamotoNagai(double M, double a, double b, double G) : M_(M), a_(a), b_(b), G_(G) {
  require_positive("MiyamotoNagai", "M", M);
  if (!(a >= 0 && std::isfinite(a))) {
    throw std::invalid_argument("MiyamotoNagai: a must be non-negative and finite, got " + fmt(a));
  }
  require_positive("MiyamotoNagai", "b", b);
  require_positive("MiyamotoNagai", "G", G);
}
std::string MiyamotoNagai::name() const {
  return make_name("MiyamotoNagai", {{"M", M_}, {"a", a_}, {"b", b_}}, G_);
}
double MiyamotoNagai::eval_impl(const Vec3& x, Vec3* acc) const {
  const double zeta = std::hypot(x.z, b_), s = a_ + zeta;
  const double D2 = x.x * x.x + x.y * x.y + s * s, D = std::sqrt(D2);
  if (acc) {
    const double f = -G_ * M_ / (D2 * D);
    *acc = {f * x.x, f * x.y, f * x.z * (s / zeta)};
  }
  return -G_ * M_ / D;
}
double MiyamotoNagai::density_impl(const Vec3& x) const {
  const double R2 = x.x * x.x + x.y * x.y;
  const double zeta = std::hypot(x.z, b_), s = a_ + zeta, D2 = R2 + s * s;
  const double num = a_ * R2 + (a_ + 3 * zeta) * s * s;
  return b_ * b_ * M_ / (4 * kPi) * num / (D2 * D2 * std::sqrt(D2) * zeta * zeta * zeta);
}

}  // namespace gcstream::potential
