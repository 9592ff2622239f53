#include "ic/jeans.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "util/quadrature.h"

namespace gcstream::ic {

double jeans_sigma_r(const RadialProfile& rho, const RadialProfile& dphi_dr, double r, double r_max) {
  if (!(r > 0) || !std::isfinite(r) || !(r_max > r))
    throw std::invalid_argument("Jeans dispersion needs 0 < r < r_max, got r = " + std::to_string(r));
  const double rho_r = rho(r);
  if (!(rho_r > 0) || !std::isfinite(rho_r))
    throw std::invalid_argument("Jeans dispersion needs rho(r) > 0 at r = " + std::to_string(r));

  // Composite Gauss-Legendre in u = ln s over panels of a factor 2 in s: power laws in s
  // are exponentials in u, so 16 nodes per panel reach double precision from r << r0
  // (where rho dPhi/ds ~ 1/s spreads over decades) to the fast-falling tail.
  static const GaussLegendre gl(16);
  const double du = std::log(2.0);
  double sum = 0;
  double u0 = std::log(r);
  const double u_max = std::log(r_max);  // +inf when untruncated
  for (int panel = 0; panel < 900; ++panel) {
    const double u1 = std::min(u0 + du, u_max);
    double part = 0;
    for (std::size_t i = 0; i < gl.x.size(); ++i) {
      const double s = std::exp(0.5 * (u0 + u1) + 0.5 * (u1 - u0) * gl.x[i]);
      part += gl.w[i] * rho(s) * dphi_dr(s) * s;
    }
    part *= 0.5 * (u1 - u0);
    sum += part;
    if (u1 >= u_max) return std::sqrt(sum / rho_r);
    // The tail beyond a panel is at most a few times that panel once the integrand
    // falls as a power law steeper than 1/s; stop when that is below rounding.
    if (part <= 1e-18 * sum && panel > 4) return std::sqrt(sum / rho_r);
    u0 = u1;
  }
  throw std::runtime_error("Jeans dispersion: int rho dPhi/dr dr does not converge beyond r = " + std::to_string(r));
}

double jeans_sigma_r(const RadialProfile& rho, const potential::SphericalPotential& potential, double r,
                     double r_max) {
  return jeans_sigma_r(rho, [&potential](double s) { return potential.dphi_dr(s); }, r, r_max);
}

double jeans_sigma_r(const potential::SphericalPotential& model, double r, double r_max) {
  return jeans_sigma_r([&model](double s) { return model.density_r(s); }, model, r, r_max);
}

}  // namespace gcstream::ic
