#include "potential/multipole.h"

#include <cmath>
#include <stdexcept>

#include "util/quadrature.h"

namespace gcstream::potential {
namespace {

// Even-l Legendre polynomials P_0, P_2, ..., P_lmax at x, and their x-derivatives.
void legendre_even(int l_max, double x, std::vector<double>& p, std::vector<double>* dp) {
  const int n = l_max / 2 + 1;
  p.assign(n, 0.0);
  if (dp) dp->assign(n, 0.0);
  double pm1 = 1, pl = x;           // P_0, P_1
  double dpm1 = 0, dpl = 1;         // P_0', P_1'
  p[0] = 1;
  for (int l = 1; l < l_max; ++l) {  // produce P_{l+1}
    const double pn = ((2 * l + 1) * x * pl - l * pm1) / (l + 1);
    const double dpn = dpm1 + (2 * l + 1) * pl;  // P'_{l+1} = P'_{l-1} + (2l+1) P_l
    pm1 = pl;
    pl = pn;
    dpm1 = dpl;
    dpl = dpn;
    if ((l + 1) % 2 == 0) {
      p[(l + 1) / 2] = pn;
      if (dp) (*dp)[(l + 1) / 2] = dpn;
    }
  }
}

// Quintic Hermite basis on t in [0, 1] and its t-derivative.
struct Hermite5 {
  double h[6], dh[6];
  explicit Hermite5(double t) {
    const double t2 = t * t, t3 = t2 * t, t4 = t3 * t, t5 = t4 * t;
    h[0] = 1 - 10 * t3 + 15 * t4 - 6 * t5;
    h[1] = t - 6 * t3 + 8 * t4 - 3 * t5;
    h[2] = 0.5 * (t2 - 3 * t3 + 3 * t4 - t5);
    h[3] = 10 * t3 - 15 * t4 + 6 * t5;
    h[4] = -4 * t3 + 7 * t4 - 3 * t5;
    h[5] = 0.5 * (t3 - 2 * t4 + t5);
    dh[0] = -30 * t2 + 60 * t3 - 30 * t4;
    dh[1] = 1 - 18 * t2 + 32 * t3 - 15 * t4;
    dh[2] = 0.5 * (2 * t - 9 * t2 + 12 * t3 - 5 * t4);
    dh[3] = 30 * t2 - 60 * t3 + 30 * t4;
    dh[4] = -12 * t2 + 28 * t3 - 15 * t4;
    dh[5] = 0.5 * (3 * t2 - 8 * t3 + 5 * t4);
  }
};

}  // namespace

Multipole::Multipole(DensityPtr rho, MultipoleGrid grid, double G, std::string label)
    : rho_(std::move(rho)), grid_(grid), label_(std::move(label)) {
  if (!rho_) throw std::invalid_argument("multipole expansion of a null density");
  if (rho_->symmetry() == Symmetry::none)
    throw std::invalid_argument("multipole expansion: " + rho_->name() + " is " + symmetry_name(rho_->symmetry()) +
                                "; the even-l expansion needs an axisymmetric, z-symmetric density");
  if (grid_.n_radial < 4 || !(grid_.r_min > 0) || !(grid_.r_max > grid_.r_min))
    throw std::invalid_argument("multipole grid needs >= 4 nodes and 0 < r_min < r_max");
  if (grid_.l_max < 0 || grid_.l_max % 2 != 0 || grid_.l_max > 400)
    throw std::invalid_argument("multipole l_max must be even, from 0 to 400");
  if (grid_.angular_points == 0) grid_.angular_points = 2 * grid_.l_max + 40;
  solve(G);
}

std::vector<double> Multipole::density_moments(double r) const {
  // rho_l(r) = (2l + 1) int_0^1 rho(r sqrt(1 - x^2), r x) P_l(x) dx for even l.
  const int n_l = grid_.l_max / 2 + 1;
  std::vector<double> out(n_l, 0.0), p;
  for (std::size_t a = 0; a < ang_x_.size(); ++a) {
    const double x = ang_x_[a];
    const double rho = rho_->density({r * std::sqrt(std::max(0.0, 1 - x * x)), 0.0, r * x});
    legendre_even(grid_.l_max, x, p, nullptr);
    for (int k = 0; k < n_l; ++k) out[k] += ang_w_[a] * rho * p[k];
  }
  for (int k = 0; k < n_l; ++k) out[k] *= 2 * (2 * k) + 1;
  return out;
}

void Multipole::solve(double G) {
  const std::size_t n = grid_.n_radial;
  const int n_l = grid_.l_max / 2 + 1;
  du_ = std::log(grid_.r_max / grid_.r_min) / static_cast<double>(n - 1);
  u_.resize(n);
  for (std::size_t k = 0; k < n; ++k) u_[k] = std::log(grid_.r_min) + du_ * static_cast<double>(k);

  const GaussLegendre ang(grid_.angular_points);  // on [-1, 1], mapped to [0, 1]
  for (std::size_t a = 0; a < ang.x.size(); ++a) {
    ang_x_.push_back(0.5 * (ang.x[a] + 1));
    ang_w_.push_back(0.5 * ang.w[a]);
  }
  const GaussLegendre rad(grid_.radial_points);

  // Scaled Green's-function integrals, always with ratios <= 1 so nothing overflows:
  // inner_l(r) = r^-(l+1) int_0^r rho_l s^(l+2) ds, outer_l(r) = r^l int_r^inf rho_l s^(1-l) ds.
  std::vector<std::vector<double>> rho_nodes(n), inner(n, std::vector<double>(n_l)), outer(n, std::vector<double>(n_l));
  for (std::size_t k = 0; k < n; ++k) rho_nodes[k] = density_moments(std::exp(u_[k]));
  // Per interval, the two Gauss sums (inner part referred to r_{k+1}, outer to r_k).
  std::vector<std::vector<double>> seg_in(n - 1, std::vector<double>(n_l, 0.0)), seg_out = seg_in;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double r_lo = std::exp(u_[k]), r_hi = std::exp(u_[k + 1]);
    for (std::size_t q = 0; q < rad.x.size(); ++q) {
      const double u = u_[k] + 0.5 * du_ * (rad.x[q] + 1), s = std::exp(u), w = 0.5 * du_ * rad.w[q];
      const auto rho_l = density_moments(s);
      // ds = s du, so rho s^(l+2) r^-(l+1) ds = rho s^2 (s/r)^(l+1) du, and likewise outside.
      const double q_in = s / r_hi, q_out = r_lo / s;
      double pow_in = q_in, pow_out = 1;  // (s/r_hi)^(l+1), (r_lo/s)^l for l = 0
      for (int j = 0; j < n_l; ++j) {
        seg_in[k][j] += w * rho_l[j] * s * s * pow_in;
        seg_out[k][j] += w * rho_l[j] * s * s * pow_out;
        pow_in *= q_in * q_in;
        pow_out *= q_out * q_out;
      }
    }
  }
  const double ratio = std::exp(-du_);  // r_k / r_{k+1}
  for (int j = 0; j < n_l; ++j) {
    const int l = 2 * j;
    // Inside r_min: rho_l ~ rho_l(r_min) (r/r_min)^alpha, with alpha from the first two nodes.
    double alpha = 0;
    if (rho_nodes[0][j] > 0 && rho_nodes[1][j] > 0) alpha = std::log(rho_nodes[1][j] / rho_nodes[0][j]) / du_;
    alpha = std::max(alpha, -2.9 - l);
    const double r0 = grid_.r_min;
    inner[0][j] = rho_nodes[0][j] * r0 * r0 / (l + 3 + alpha);
    for (std::size_t k = 0; k + 1 < n; ++k) inner[k + 1][j] = std::pow(ratio, l + 1) * inner[k][j] + seg_in[k][j];
    // Beyond r_max: a power-law tail rho_l ~ s^-beta if the density has not vanished there.
    double beta = 0;
    const double rho_end = rho_nodes[n - 1][j];
    if (rho_end != 0 && rho_nodes[n - 2][j] != 0 && rho_nodes[n - 2][j] * rho_end > 0)
      beta = -std::log(rho_end / rho_nodes[n - 2][j]) / du_;
    const double rN = grid_.r_max;
    outer[n - 1][j] = (rho_end != 0 && beta + l - 2 > 0) ? rho_end * rN * rN / (beta + l - 2) : 0.0;
    for (std::size_t k = n - 1; k-- > 0;) outer[k][j] = std::pow(ratio, l) * outer[k + 1][j] + seg_out[k][j];
  }

  // Phi_l = -4 pi G / (2l+1) (inner + outer); dPhi_l/dr = -4 pi G/(2l+1) (-(l+1) inner + l outer) / r;
  // d2Phi_l/dr2 from the radial Poisson equation.
  nodes_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double r = std::exp(u_[k]);
    Node& nd = nodes_[k];
    nd.f.resize(n_l);
    nd.fu.resize(n_l);
    nd.fuu.resize(n_l);
    for (int j = 0; j < n_l; ++j) {
      const int l = 2 * j;
      const double c = -4 * M_PI * G / (2 * l + 1);
      const double phi = c * (inner[k][j] + outer[k][j]);
      const double dphi = c * (-(l + 1) * inner[k][j] + l * outer[k][j]) / r;
      const double d2phi = 4 * M_PI * G * rho_nodes[k][j] - 2 * dphi / r + l * (l + 1) * phi / (r * r);
      nd.f[j] = phi;
      nd.fu[j] = r * dphi;
      nd.fuu[j] = r * r * d2phi + r * dphi;
    }
  }
}

double Multipole::eval_polar(double r, double x, double* dphi_dr, double* dphi_dx, double* d2phi_drdx) const {
  const int n_l = grid_.l_max / 2 + 1;
  std::vector<double> p, dp;
  const bool want_dx = dphi_dx || d2phi_drdx;
  legendre_even(grid_.l_max, x, p, want_dx ? &dp : nullptr);
  double phi = 0, dr = 0, dx = 0, drdx = 0;
  const std::size_t n = u_.size();
  const double u = std::log(r);
  if (u <= u_.front()) {
    // Uniform-density core for l = 0, r^l for the rest.
    const Node& nd = nodes_.front();
    const double r0 = grid_.r_min, s = r / r0;
    for (int j = 0; j < n_l; ++j) {
      const int l = 2 * j;
      double f, fr;
      if (l == 0) {
        const double d0 = nd.fu[0] / r0;  // dPhi_0/dr at r_min
        f = nd.f[0] + 0.5 * d0 * (r * r - r0 * r0) / r0;
        fr = d0 * r / r0;
      } else {
        f = nd.f[j] * std::pow(s, l);
        fr = l * f / std::max(r, 1e-300);
      }
      phi += f * p[j];
      dr += fr * p[j];
      if (want_dx) dx += f * dp[j], drdx += fr * dp[j];
    }
  } else if (u >= u_.back()) {
    const Node& nd = nodes_.back();
    const double s = grid_.r_max / r;
    for (int j = 0; j < n_l; ++j) {
      const int l = 2 * j;
      const double f = nd.f[j] * std::pow(s, l + 1);
      phi += f * p[j];
      dr += -(l + 1) * f / r * p[j];
      if (want_dx) dx += f * dp[j], drdx += -(l + 1) * f / r * dp[j];
    }
  } else {
    const std::size_t k = std::min(n - 2, static_cast<std::size_t>((u - u_.front()) / du_));
    const double t = (u - u_[k]) / du_;
    const Hermite5 H(t);
    const Node &a = nodes_[k], &b = nodes_[k + 1];
    const double h = du_, h2 = du_ * du_;
    for (int j = 0; j < n_l; ++j) {
      const double f = a.f[j] * H.h[0] + h * a.fu[j] * H.h[1] + h2 * a.fuu[j] * H.h[2] + b.f[j] * H.h[3] +
                       h * b.fu[j] * H.h[4] + h2 * b.fuu[j] * H.h[5];
      const double fu = (a.f[j] * H.dh[0] + b.f[j] * H.dh[3]) / h + a.fu[j] * H.dh[1] + b.fu[j] * H.dh[4] +
                        h * (a.fuu[j] * H.dh[2] + b.fuu[j] * H.dh[5]);
      phi += f * p[j];
      dr += fu / r * p[j];
      if (want_dx) dx += f * dp[j], drdx += fu / r * dp[j];
    }
  }
  if (dphi_dr) *dphi_dr = dr;
  if (dphi_dx) *dphi_dx = dx;
  if (d2phi_drdx) *d2phi_drdx = drdx;
  return phi;
}

double Multipole::eval_impl(const Vec3& X, Vec3* acc) const {
  const double r = norm(X);
  if (r == 0) {
    if (acc) *acc = Vec3{};
    return eval_polar(grid_.r_min * 1e-6, 0.0, nullptr, nullptr);
  }
  const double x = X.z / r;
  double dr = 0, dx = 0;
  const double phi = eval_polar(r, x, acc ? &dr : nullptr, acc ? &dx : nullptr);
  if (acc) {
    // grad Phi = Phi_r X/r + Phi_x (e_z / r - z X / r^3)
    const double c = dr / r - dx * X.z / (r * r * r);
    *acc = Vec3{-c * X.x, -c * X.y, -(c * X.z + dx / r)};
  }
  return phi;
}

}  // namespace gcstream::potential
