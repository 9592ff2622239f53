#pragma once
// Isotropic Jeans equation for a spherical tracer in a spherical potential:
// sigma_r^2(r) = (1 / rho(r)) int_r^r_max rho(s) dPhi/ds(s) ds   (r_max = inf by default;
// a finite r_max gives the dispersion of a tracer truncated there, sigma_r(r_max) = 0).
#include <functional>
#include <limits>

#include "potential/potential.h"

namespace gcstream::ic {

using RadialProfile = std::function<double(double r)>;

// The core: tracer density rho(r) and radial force dPhi/dr(r) as functors.
// Throws std::invalid_argument unless 0 < r < r_max and rho(r) > 0, and
// std::runtime_error if the outer integral does not converge.
double jeans_sigma_r(const RadialProfile& rho, const RadialProfile& dphi_dr, double r,
                     double r_max = std::numeric_limits<double>::infinity());

// A tracer density in a separate total potential (e.g. stars inside a subhalo).
double jeans_sigma_r(const RadialProfile& rho, const potential::SphericalPotential& potential, double r,
                     double r_max = std::numeric_limits<double>::infinity());

// A self-gravitating sphere: its own density in its own potential.
double jeans_sigma_r(const potential::SphericalPotential& model, double r,
                     double r_max = std::numeric_limits<double>::infinity());

}  // namespace gcstream::ic
