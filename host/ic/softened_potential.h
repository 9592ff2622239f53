#pragma once
#include <functional>
#include <vector>

#include "potential/potential.h"

namespace gcstream::ic {

// The potential a particle with softening eps_self feels from a spherical mass
// distribution whose particles have softening eps_other: the density convolved with
// the Plummer pair kernel of eps = (eps_self + eps_other)/2. Sampling velocities in this
// potential (Barnes 2012) makes a softened N-body realisation start in equilibrium,
// instead of expanding by a few per cent when eps is not small against the core.
// Shell theorem for the kernel: a shell of mass m and radius s contributes
// -G m [sqrt((r+s)^2 + eps^2) - sqrt((r-s)^2 + eps^2)] / (2 r s).
class SoftenedSphere final : public potential::SphericalPotential {
 public:
  using Profile = std::function<double(double)>;
  // rho and M(<r) of the sphere; scale: its characteristic radius; extent: radius
  // beyond which rho = 0 (infinity if none).
  SoftenedSphere(Profile rho, Profile enclosed_mass, double scale, double extent, double eps, double G);

  std::string name() const override { return "softened sphere"; }
  double phi_r(double r) const override;
  double dphi_dr(double r) const override;
  double density_r(double r) const override { return rho_(r); }
  double enclosed_mass(double r) const override { return mass_(r); }

 private:
  double exact(double r, double* dphi) const;  // the shell integral itself
  Profile rho_, mass_;
  double eps_, G_, total_;
  std::vector<double> ln_r_, phi_, dphi_;  // table in ln r, interpolated with cubic Hermite
  std::vector<double> shell_s_, shell_m_;  // quadrature: shell radii and masses
};

}  // namespace gcstream::ic
