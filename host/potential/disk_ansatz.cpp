#include "potential/disk_ansatz.h"

#include <cmath>

namespace gcstream::potential {

DiskAnsatz::DiskAnsatz(const DiskParams& params, double G) : p_(params), four_pi_G_(4 * M_PI * G) {
  validate(p_, "disk");
}

DiskAnsatz::Surface DiskAnsatz::surface(double r) const {
  if (r <= 0) {
    // With a hole Sigma vanishes faster than any power at the centre.
    if (p_.r_hole > 0) return {0, 0, 0};
    r = 0;
  }
  const double rd = p_.r_d;
  const double hole = p_.r_hole > 0 ? p_.r_hole / r : 0.0;
  if (hole > 700) return {0, 0, 0};
  const double f = -hole - r / rd + p_.eps * std::cos(r / rd);
  const double df = (p_.r_hole > 0 ? hole / r : 0.0) - 1 / rd - p_.eps * std::sin(r / rd) / rd;
  const double d2f = (p_.r_hole > 0 ? -2 * hole / (r * r) : 0.0) - p_.eps * std::cos(r / rd) / (rd * rd);
  const double s = p_.sigma0 * std::exp(f);
  return {s, s * df, s * (d2f + df * df)};
}

DiskAnsatz::Vertical DiskAnsatz::vertical(double z) const {
  const double az = std::fabs(z), sgn = z < 0 ? -1.0 : 1.0;
  if (p_.z_d > 0) {
    const double zd = p_.z_d, a = az / zd, em1 = std::expm1(-a);  // e^-a - 1
    return {(em1 + 1) / (2 * zd), 0.5 * zd * (em1 + a), -0.5 * sgn * em1};
  }
  if (p_.z_d < 0) {
    const double d = -p_.z_d, y = az / (2 * d);
    const double sech = 1 / std::cosh(y);
    const double log_cosh = y + std::log1p(std::exp(-2 * y)) - std::log(2.0);
    return {sech * sech / (4 * d), d * log_cosh, 0.5 * sgn * std::tanh(y)};
  }
  return {0.0, 0.5 * az, 0.5 * sgn};  // thin sheet: h is a delta function
}

double DiskAnsatz::density(double R, double z) const {
  if (p_.z_d == 0) return 0.0;
  return surface(R).s * vertical(z).h;
}

DiskAnsatz::Terms DiskAnsatz::terms(double R, double z) const {
  const double r = std::hypot(R, z);
  const Surface S = surface(r);
  const Vertical V = vertical(z);
  const double lap_s = r > 0 ? S.d2s + 2 * S.ds / r : 0.0;
  const double cross = r > 0 ? 2 * S.ds * V.dH * z / r : 0.0;
  return {S.s, V.h, V.H * lap_s + cross};
}

double DiskAnsatz::ansatz_density(double R, double z) const {
  const Terms t = terms(R, z);
  return t.sigma_r * t.h + t.rest;
}

double DiskAnsatz::residual_density(double R, double z) const {
  // Sigma(R) h - Sigma(r) h is formed first, so the two large terms cancel accurately.
  const Terms t = terms(R, z);
  const double sheet = p_.z_d == 0 ? 0.0 : (surface(R).s - t.sigma_r) * t.h;
  return sheet - t.rest;
}

double DiskAnsatz::potential(double R, double z, double* aR, double* az) const {
  const double r = std::hypot(R, z);
  const Surface S = surface(r);
  const Vertical V = vertical(z);
  if (aR) *aR = r > 0 ? -four_pi_G_ * S.ds * (R / r) * V.H : 0.0;
  if (az) *az = -four_pi_G_ * ((r > 0 ? S.ds * (z / r) * V.H : 0.0) + S.s * V.dH);
  return four_pi_G_ * S.s * V.H;
}

}  // namespace gcstream::potential
