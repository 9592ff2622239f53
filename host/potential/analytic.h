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
#include <cmath>
#include <string>
#include <utility>

#include "potential/potential.h"
#include "units.h"

namespace gcstream::potential {

// Phi = -G M / r; all the mass sits at the origin, so density is 0 for r > 0
// (+inf at r = 0), Phi(0) = -inf, and M(<r) = M for r > 0.
class PointMass final : public SphericalPotential {
 public:
  explicit PointMass(double M, double G = units::G);
  std::string name() const override;
  double phi_r(double r) const override { return -G_ * M_ / r; }
  double dphi_dr(double r) const override { return G_ * M_ / (r * r); }
  double density_r(double r) const override;
  double enclosed_mass(double r) const override { return r > 0 ? M_ : 0.0; }
  double mass() const { return M_; }

 private:
  double M_, G_;
};

// What the spheres below share: a mass M (NFW: the scale mass), a scale radius a and G,
// each checked positive and finite in that order, and a name that shows them
// ("Plummer(M=1e8, a=0.5)", G only where it is not units::G).
class ScaledSphere : public SphericalPotential {
 public:
  std::string name() const override;
  double scale_radius() const { return a_; }

 protected:
  struct Keys {
    const char* model;
    const char* mass;    // "M" or "M_s"
    const char* radius;  // "a", "r0" or "r_s"
  };
  ScaledSphere(Keys keys, double M, double a, double G);
  // A third parameter shown after the radius (Dehnen's gamma); none when key is null.
  void show_also(const char* key, double value) { extra_ = {key, value}; }

  double M_, a_, G_;

 private:
  Keys keys_;
  std::pair<const char*, double> extra_{nullptr, 0.0};
};

// Phi = -G M / sqrt(r^2 + a^2), rho = 3 M / (4 pi a^3) (1 + r^2/a^2)^(-5/2).
class Plummer final : public ScaledSphere {
 public:
  Plummer(double M, double a, double G = units::G) : ScaledSphere({"Plummer", "M", "a"}, M, a, G) {}
  double phi_r(double r) const override { return -G_ * M_ / std::hypot(r, a_); }
  double dphi_dr(double r) const override;
  double density_r(double r) const override;
  double enclosed_mass(double r) const override;
  double mass() const { return M_; }
};

// Phi = -G M / (r + a), rho = M a / (2 pi r (r + a)^3), M(<r) = M r^2 / (r + a)^2.
class Hernquist final : public ScaledSphere {
 public:
  Hernquist(double M, double a, double G = units::G) : ScaledSphere({"Hernquist", "M", "a"}, M, a, G) {}
  double phi_r(double r) const override { return -G_ * M_ / (r + a_); }
  double dphi_dr(double r) const override { return G_ * M_ / ((r + a_) * (r + a_)); }
  double density_r(double r) const override;
  double enclosed_mass(double r) const override;
  double mass() const { return M_; }
};

// Dehnen (1993): rho = (3-gamma) M / (4 pi r0^3) (r/r0)^-gamma (1 + r/r0)^(gamma-4),
// M(<r) = M (r/(r+r0))^(3-gamma),
// Phi = -G M / ((2-gamma) r0) [1 - (r/(r+r0))^(2-gamma)]  (gamma != 2),
// Phi = (G M / r0) ln(r/(r+r0))                         (gamma = 2, Jaffe).
// One expression covers every gamma, including gamma -> 2, without cancellation.
// gamma = 0 is the cored model, gamma = 1 Hernquist. Phi(0) = -G M/((2-gamma) r0) for
// gamma < 2 and -inf for gamma >= 2.
class Dehnen final : public ScaledSphere {
 public:
  Dehnen(double M, double r0, double gamma, double G = units::G);
  double phi_r(double r) const override;
  double dphi_dr(double r) const override;
  double density_r(double r) const override;
  double enclosed_mass(double r) const override { return M_ * std::pow(1 / (1 + a_ / r), 3 - gamma_); }
  double mass() const { return M_; }
  double gamma() const { return gamma_; }
  // The radius enclosing M/2: r0 / (2^(1/(3-gamma)) - 1).
  double half_mass_radius() const;

 private:
  double gamma_;
};

// Navarro-Frenk-White, parametrised by the scale mass M_s = 4 pi rho_s r_s^3 (the
// total mass diverges logarithmically): rho = rho_s / ((r/r_s)(1 + r/r_s)^2),
// Phi = -G M_s ln(1 + r/r_s) / r, M(<r) = M_s [ln(1+x) - x/(1+x)], x = r/r_s.
// Phi(0) = -G M_s / r_s; M(<r) -> inf as r -> inf.
class NFW final : public ScaledSphere {
 public:
  NFW(double M_s, double r_s, double G = units::G) : ScaledSphere({"NFW", "M_s", "r_s"}, M_s, r_s, G) {}
  double phi_r(double r) const override;
  double dphi_dr(double r) const override;
  double density_r(double r) const override;
  double enclosed_mass(double r) const override;
  double scale_mass() const { return M_; }
  double rho_s() const;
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
  Symmetry symmetry() const override { return Symmetry::axisymmetric; }

 protected:
  double eval_impl(const Vec3& x, Vec3* acc) const override;
  double density_impl(const Vec3& x) const override;

 private:
  double M_, a_, b_, G_;
};

}  // namespace gcstream::potential
