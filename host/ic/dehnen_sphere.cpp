#include "ic/dehnen_sphere.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "ic/softened_potential.h"
#include "potential/analytic.h"

namespace gcstream::ic {

ErgodicDF dehnen_df(const DehnenSphereParams& p) {
  auto sphere = std::make_shared<potential::Dehnen>(p.mass, p.r0, p.gamma);  // validates M0, r0, gamma
  auto rho = [sphere](double r) { return sphere->density_r(r); };
  auto mass = [sphere](double r) { return sphere->enclosed_mass(r); };
  potential::SphericalPtr pot = sphere;
  if (p.softened_df && p.softening > 0)
    pot = std::make_shared<SoftenedSphere>(rho, mass, p.r0, INFINITY, p.softening, units::G);
  return ErgodicDF(rho, {pot}, p.r0, mass);
}

SampledSystem sample_dehnen_sphere(const DehnenSphereParams& p, std::uint64_t seed, std::size_t n) {
  if (!(p.particle_mass > 0) || p.particle_mass > p.mass)
    throw std::invalid_argument("Dehnen sphere: particle_mass must be in (0, M0]");
  if (!(p.softening >= 0)) throw std::invalid_argument("Dehnen sphere: softening must be >= 0");
  const ErgodicDF df = dehnen_df(p);
  SampleOptions o;
  o.n = n ? n : static_cast<std::size_t>(std::llround(p.mass_fraction * p.mass / p.particle_mass));
  o.mass_fraction = p.mass_fraction;
  o.softening = p.softening;
  o.seed = seed;
  return sample_ergodic(df, o);
}

}  // namespace gcstream::ic
