#include "ic/dehnen_sphere.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "potential/analytic.h"

namespace gcstream::ic {

ErgodicDF dehnen_df(const DehnenSphereParams& p) {
  auto sphere = std::make_shared<potential::Dehnen>(p.mass, p.r0, p.gamma);  // validates M0, r0, gamma
  return ErgodicDF([sphere](double r) { return sphere->density_r(r); }, {sphere}, p.r0,
                   [sphere](double r) { return sphere->enclosed_mass(r); });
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
