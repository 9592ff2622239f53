#include "ic/softened_potential.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "util/quadrature.h"

namespace gcstream::ic {

SoftenedSphere::SoftenedSphere(Profile rho, Profile enclosed_mass, double scale, double extent, double eps, double G)
    : rho_(std::move(rho)), mass_(std::move(enclosed_mass)), eps_(eps), G_(G) {
  if (!(eps > 0) || !(scale > 0)) throw std::invalid_argument("softened sphere needs eps > 0 and scale > 0");
  // Shells: Gauss-Legendre in ln s on panels from 1e-6 scale to the extent (or 1e6 scale).
  const double s_lo = 1e-6 * scale, s_hi = std::min(extent, 1e6 * scale);
  const GaussLegendre gl(12);
  const int panels = 240;
  const double a = std::log(s_lo), b = std::log(s_hi);
  for (int p = 0; p < panels; ++p) {
    const double u0 = a + (b - a) * p / panels, u1 = a + (b - a) * (p + 1) / panels;
    for (std::size_t i = 0; i < gl.x.size(); ++i) {
      const double u = 0.5 * (u0 + u1) + 0.5 * (u1 - u0) * gl.x[i];
      const double s = std::exp(u);
      shell_s_.push_back(s);
      shell_m_.push_back(0.5 * (u1 - u0) * gl.w[i] * 4 * M_PI * s * s * s * rho_(s));
    }
  }
  total_ = mass_(INFINITY);
  // The inner point mass below s_lo is negligible by construction (M(1e-6 scale) ~ 0).
  const std::size_t n = 500;
  const double l0 = std::log(1e-5 * scale), l1 = std::log(1e5 * scale);
  for (std::size_t k = 0; k < n; ++k) {
    const double lr = l0 + (l1 - l0) * k / (n - 1);
    double d = 0;
    const double phi = exact(std::exp(lr), &d);
    ln_r_.push_back(lr);
    phi_.push_back(phi);
    dphi_.push_back(d);
  }
}

double SoftenedSphere::exact(double r, double* dphi) const {
  double phi = 0, d = 0;
  const double e2 = eps_ * eps_;
  for (std::size_t i = 0; i < shell_s_.size(); ++i) {
    const double s = shell_s_[i], m = shell_m_[i];
    const double A = std::sqrt((r + s) * (r + s) + e2), B = std::sqrt((r - s) * (r - s) + e2);
    // (A - B) without cancellation: ((r+s)^2 - (r-s)^2) / (A + B) = 4 r s / (A + B).
    const double diff = 4 * r * s / (A + B);
    phi -= G_ * m * diff / (2 * r * s);
    // d/dr [diff / r] = [((r+s)/A - (r-s)/B) - diff / r] / r
    d -= G_ * m / (2 * s) * (((r + s) / A - (r - s) / B) - diff / r) / r;
  }
  if (dphi) *dphi = d;
  return phi;
}

double SoftenedSphere::phi_r(double r) const {
  const double lr = std::log(std::max(r, 1e-300));
  if (lr <= ln_r_.front()) return phi_.front();
  if (lr >= ln_r_.back()) return -G_ * total_ / r;
  const std::size_t k = std::min<std::size_t>(
      ln_r_.size() - 2, static_cast<std::size_t>((lr - ln_r_.front()) / (ln_r_[1] - ln_r_[0])));
  // Cubic Hermite in ln r with dPhi/dln r = r dPhi/dr.
  const double h = ln_r_[k + 1] - ln_r_[k], t = (lr - ln_r_[k]) / h;
  const double r0 = std::exp(ln_r_[k]), r1 = std::exp(ln_r_[k + 1]);
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * phi_[k] + (t3 - 2 * t2 + t) * h * r0 * dphi_[k] + (-2 * t3 + 3 * t2) * phi_[k + 1] +
         (t3 - t2) * h * r1 * dphi_[k + 1];
}

double SoftenedSphere::dphi_dr(double r) const {
  const double lr = std::log(std::max(r, 1e-300));
  if (lr <= ln_r_.front()) return dphi_.front() * r / std::exp(ln_r_.front());  // harmonic core
  if (lr >= ln_r_.back()) return G_ * total_ / (r * r);
  const std::size_t k = std::min<std::size_t>(
      ln_r_.size() - 2, static_cast<std::size_t>((lr - ln_r_.front()) / (ln_r_[1] - ln_r_[0])));
  const double h = ln_r_[k + 1] - ln_r_[k], t = (lr - ln_r_[k]) / h;
  const double r0 = std::exp(ln_r_[k]), r1 = std::exp(ln_r_[k + 1]);
  const double t2 = t * t;
  const double dphi_du = ((6 * t2 - 6 * t) * phi_[k] + (3 * t2 - 4 * t + 1) * h * r0 * dphi_[k] +
                          (-6 * t2 + 6 * t) * phi_[k + 1] + (3 * t2 - 2 * t) * h * r1 * dphi_[k + 1]) /
                         h;
  return dphi_du / r;
}

}  // namespace gcstream::ic
