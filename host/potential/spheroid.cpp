#include "potential/spheroid.h"

#include <cmath>
#include <limits>

namespace gcstream::potential {

SpheroidDensity::SpheroidDensity(const SpheroidParams& params) : p_(params) { validate(p_, "spheroid"); }

double SpheroidDensity::operator()(double R, double z) const {
  const double m = std::sqrt(R * R + (z / p_.q) * (z / p_.q));
  if (m == 0) return p_.gamma > 0 ? std::numeric_limits<double>::infinity() : (p_.gamma == 0 ? p_.rho0 : 0.0);
  const double x = m / p_.r0;
  double rho = p_.rho0 * std::pow(x, -p_.gamma) * std::pow(1 + x, p_.gamma - p_.beta);
  if (p_.r_cut > 0) rho *= std::exp(-(m / p_.r_cut) * (m / p_.r_cut));
  return rho;
}

}  // namespace gcstream::potential
