#pragma once
// Closed-form potential-density pairs (docs/physics.md#host-galaxy): point mass, Plummer, Hernquist,
// Dehnen (any inner slope 0 <= gamma < 3), NFW and the Miyamoto-Nagai disc.
//
// All are immutable. Each constructor takes the model parameters and G (units::G by
// default) and throws std::invalid_argument, naming the model and the parameter, when
// a mass or length is not positive and finite, or gamma is outside [0, 3).
//
// The formulas are written to avoid cancellation (log1p, expm1, series), so potential,
// force, density and enclosed mass keep about 1e-14 relative accuracy from 1e-6 to 1e6
// scale radii. At r = 0 the acceleration is 0 (SphericalPotential), the potential is
// its finite central value or -inf where it diverges, and a cusped density is +inf.
#include <string>

#include "potential/potential.h"
#include "units.h"

namespace gcstream::potential {

// Phi = -G M / r; all the mass sits at the origin, so density is 0 for r > 0
// (+inf at r = 0), Phi(0) = -inf, and M(<r) = M for r > 0.
class PointMass final : public SphericalPotential {
 public:
  explicit PointMass(double M, double G = units::G);
  std::string name() const override;
  double phi_r(double r) const override;
  double dphi_dr(double r) const override;
  double density_r(double r) const override;
  double enclosed_mass(double r) const override;
  double mass() const { return M_; }

 private:
  double M_, G_;
};

// Phi = -G M / sqrt(r^2 + a^2), rho = 3 M / (4 pi a^3) (1 + r^2/a^2)^(-5/2).
class Plummer final : public SphericalPotential {
 public:
  Plummer(double M, double a, double G = units::G);
  std::string name() const override;
  double phi_r(double r) const override;
  double dphi_dr(double r) const override;
  double density_r(double r) const override;
  double enclosed_mass(double r) const override;
  double mass() const { return M_; }
  double scale_radius() const { return a_; }

 private:
  double M_, a_, G_;
};

// Phi = -G M / (r + a), rho = M a / (2 pi r (r + a)^3), M(<r) = M r^2 / (r + a)^2.
class Hernquist final : public SphericalPotential {
 public:
  Hernquist(double M, double a, double G = units::G);
  std::string name() const override;
  double phi_r(double r) const override;
  double dphi_dr(double r) const override;
  double density_r(double r) const override;
  double enclosed_mass(double r) const override;
  double mass() const { return M_; }
  double scale_radius() const { return a_; }

 private:
  double M_, a_, G_;
};

// Dehnen (1993): rho = (3-gamma) M / (4 pi r0^3) (r/r0)^-gamma (1 + r/r0)^(gamma-4),
// M(<r) = M (r/(r+r0))^(3-gamma),
// Phi = -G M / ((2-gamma) r0) [1 - (r/(r+r0))^(2-gamma)]  (gamma != 2),
// Phi = (G M / r0) ln(r/(r+r0))                         (gamma = 2, Jaffe).
// One expression covers every gamma, including gamma -> 2, without cancellation.
// gamma = 0 is the cored model, gamma = 1 Hernquist. Phi(0) = -G M/((2-gamma) r0) for
// gamma < 2 and -inf for gamma >= 2.
class Dehnen final : public SphericalPotential {
 public:
  Dehnen(double M, double r0, double gamma, double G = units::G);
  std::string name() const override;
  double phi_r(double r) const override;
  double dphi_dr(double r) const override;
  double density_r(double r) const override;
  double enclosed_mass(double r) const override;
  double mass() const { return M_; }
  double scale_radius() const { return r0_; }
  double gamma() const { return gamma_; }
  // The radius enclosing M/2: r0 / (2^(1/(3-gamma)) - 1).
  double half_mass_radius() const;

 private:
  double M_, r0_, gamma_, G_;
};

// Navarro-Frenk-White, parametrised by the scale mass M_s = 4 pi rho_s r_s^3 (the
// total mass diverges logarithmically): rho = rho_s / ((r/r_s)(1 + r/r_s)^2),
// Phi = -G M_s ln(1 + r/r_s) / r, M(<r) = M_s [ln(1+x) - x/(1+x)], x = r/r_s.
// Phi(0) = -G M_s / r_s; M(<r) -> inf as r -> inf.
class NFW final : public SphericalPotential {
 public:
  NFW(double M_s, double r_s, double G = units::G);
  std::string name() const override;
  double phi_r(double r) const override;
  double dphi_dr(double r) const override;
  double density_r(double r) const override;
  double enclosed_mass(double r) const override;
  double scale_mass() const { return Ms_; }
  double scale_radius() const { return rs_; }
  double rho_s() const;

 private:
  double Ms_, rs_, G_;
};

// Miyamoto & Nagai (1975) axisymmetric disc about the z axis:
// Phi = -G M / sqrt(R^2 + (a + sqrt(z^2 + b^2))^2). b > 0 is required (b = 0 is the
// infinitely thin Kuzmin disc); a = 0 is allowed and gives the Plummer sphere of scale b.
class MiyamotoNagai final : public Potential {
 public:
  MiyamotoNagai(double M, double a, double b, double G = units::G);
  std::string name() const override;
  double mass() const { return M_; }
  double a() const { return a_; }
  double b() const { return b_; }

 protected:
  double eval_impl(const Vec3& x, Vec3* acc) const override;
  double density_impl(const Vec3& x) const override;

 private:
  double M_, a_, b_, G_;
};

}  // namespace gcstream::potential
