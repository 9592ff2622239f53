#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "units.h"
#include "util/particles.h"

namespace gcstream::ic {

// King (1966) globular cluster (docs/physics.md#globular-cluster); defaults are the paper's GC.
struct KingParams {
  double W0 = 2.5;             // central dimensionless potential depth, (0, 15]
  double r_t = 0.1;            // tidal radius, kpc
  double mass = 5e4;           // total mass, Msun
  double particle_mass = 5.0;  // Msun, (0, mass]
  double softening = 0.002;    // Plummer softening of each star, kpc

  // Throws std::invalid_argument naming the offending parameter and its allowed range.
  void validate() const;
};

// The lowered isothermal sphere: f(E) = A [exp((Phi_t - E) / sigma^2) - 1] for E < Phi_t.
// The Poisson equation for W = (Phi_t - Phi) / sigma^2 is solved in King units
// (x = r / r_K, W(0) = W0, W'(0) = 0) out to W(x_t) = 0, then scaled so that the model
// has tidal radius r_t and mass M. Radii in kpc, velocities km/s, masses Msun.
class KingModel {
 public:
  explicit KingModel(const KingParams& params = KingParams{}, double G = units::G);

  const KingParams& params() const { return params_; }
  double G() const { return G_; }

  double W(double r) const;             // dimensionless potential; 0 outside r_t
  double rho(double r) const;           // Msun / kpc^3; 0 outside r_t
  double mass_within(double r) const;   // M(<r); M outside r_t
  double potential(double r) const;     // Phi: Phi_t - sigma^2 W inside, -G M / r outside
  double psi(double r) const { return sigma2_ * W(r); }  // Phi_t - Phi(r), >= 0 inside
  double radius_of_mass(double m) const;  // inverse of mass_within, m in [0, M]

  double tidal_radius() const { return params_.r_t; }
  double phi_t() const { return -G_ * params_.mass / params_.r_t; }
  double sigma() const;                 // velocity scale of the DF, km/s
  double rho0() const { return rho0_; }  // central density
  double king_radius() const { return r_K_; }  // r_K^2 = 9 sigma^2 / (4 pi G rho0)
  double concentration() const;         // c = log10(r_t / r_K)
  double half_mass_radius() const { return r_half_; }

  // Normalised DF, Msun / (kpc^3 (km/s)^3): rho(r) = integral f(Phi(r) + v^2/2) d^3v.
  // A = rho0 / (g(W0) (2 pi sigma^2)^(3/2)); zero for E >= Phi_t.
  double df(double E) const;

  // rho(W) / rho1 = exp(W) erf(sqrt W) - sqrt(4W/pi) (1 + 2W/3), evaluated without
  // cancellation at small W.
  static double density_shape(double W);

 private:
  struct Node {
    double W, P, Q;  // W and its first two derivatives in t = ln x
  };
  // Quintic Hermite interpolation of W and dW/dt at t = ln(r / r_K), inside the table.
  void interpolate(double t, double& W, double& P) const;

  KingParams params_;
  double G_;
  double x_min_ = 0;   // first table node; a series expansion covers x < x_min
  double c4_ = 0;      // W = W0 - 1.5 x^2 + c4 x^4 near the centre
  double x_t_ = 0;     // tidal radius in King units
  double sigma2_ = 0, rho0_ = 0, rho1_ = 0, r_K_ = 0, r_half_ = 0;
  std::vector<double> t_;  // node abscissae, uniform except the last cell
  std::vector<Node> node_;
  std::vector<double> m_;  // M(<x) / M at the nodes, for the inverse CDF
};

// Equal-mass N-body realisation: positions from M(<r), speeds from the DF at each radius,
// isotropic directions, centre of mass at rest at the origin. n = 0: round(M / particle_mass).
// Particle i draws from Rng(seed, i), so the result is fixed by the seed alone.
Particles sample(const KingModel& model, std::uint64_t seed, std::size_t n = 0);

}  // namespace gcstream::ic
