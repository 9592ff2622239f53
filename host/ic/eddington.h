#pragma once
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "potential/potential.h"
#include "util/particles.h"

namespace gcstream::ic {

// The ergodic distribution function f(eps) of a spherical tracer density rho(r) in a
// spherical total potential (its own, or its own plus others), by Eddington's
// inversion on a fine logarithmic grid: f(eps) = 1/(sqrt 8 pi^2) d/deps
// int_0^eps (drho/dPsi) dPsi / sqrt(eps - Psi), eps = Psi - v^2/2, Psi = -Phi_total.
// The inner integral is exact for piecewise-linear drho/dPsi; f is log-log linear
// between nodes.
struct EddingtonGrid {
  std::size_t nodes = 4000;
  double r_min = 1e-5;  // in units of the tracer's scale radius
  double r_max = 1e5;
};

class ErgodicDF {
 public:
  using Grid = EddingtonGrid;
  using Profile = std::function<double(double r)>;

  // rho: tracer density; potentials: components of the total potential (summed);
  // enclosed_mass: the tracer's M(<r) if known in closed form (else integrated);
  // scale: a characteristic radius of the tracer (the grid is relative to it).
  // extent: radius beyond which rho = 0 (a King model's r_t), infinity if none; f then
  // vanishes for eps <= Psi(extent) and is tabulated in eps - Psi(extent).
  ErgodicDF(Profile rho, std::vector<potential::SphericalPtr> potentials, double scale, Profile enclosed_mass = {},
            Grid grid = Grid(), double extent = INFINITY);

  double f(double eps) const;               // 0 for eps <= 0
  double psi(double r) const;               // relative potential -Phi_total(r)
  double enclosed_mass(double r) const;     // tracer mass within r
  double total_mass() const { return m_total_; }
  double radius_enclosing(double mass) const;

  double extent() const { return extent_; }

  // Relative energy drawn from the density f(eps) on (0, eps_max), exactly for the
  // log-log-linear f; u is uniform in [0, 1).
  double draw_energy(double eps_max, double u) const;

 private:
  double cumulative_f(double eps) const;  // int_0^eps f

  Profile rho_, mass_;
  std::vector<potential::SphericalPtr> pots_;
  std::vector<double> ln_r_, ln_m_;             // tracer M(<r) table
  std::vector<double> ln_eps_, ln_f_, cum_f_;  // ln(eps - psi_edge), ascending
  double m_total_ = 0;
  double extent_ = INFINITY;
  double psi_edge_ = 0;  // Psi at the edge of a finite model, 0 otherwise
};

struct SampleOptions {
  std::size_t n = 0;            // number of particles
  double mass_fraction = 0.995;  // sample inside the radius enclosing this fraction (1: all, finite models)
  double softening = 0;         // kpc
  std::uint64_t seed = 1;
  unsigned threads = 0;         // 0: hardware concurrency; results do not depend on it
};

struct SampledSystem {
  Particles particles;
  double truncation_radius = 0;  // kpc, the radius enclosing mass_fraction
  double mass_fraction = 0;
  double sampled_mass = 0;       // the particles' total mass (mass_fraction * M)
};

// Positions from M(<r) (inside the truncation radius), speeds from f(Psi - v^2/2),
// isotropic directions; equal masses; centre-of-mass velocity removed, density centre
// at the origin.
SampledSystem sample_ergodic(const ErgodicDF& df, const SampleOptions& options);

// The same for a component of total mass `mass` in particles of `particle_mass`
// (n = 0: as many as mass_fraction * mass / particle_mass). `what` names the component
// in the error for an impossible particle mass or softening.
SampledSystem sample_component(const ErgodicDF& df, const std::string& what, double mass, double particle_mass,
                               double mass_fraction, double softening, std::uint64_t seed, std::size_t n);

}  // namespace gcstream::ic
