#include "ic/stellar_component.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "potential/analytic.h"

namespace gcstream::ic {

ErgodicDF stellar_component_df(const StellarComponentParams& s, const DehnenSphereParams& h) {
  auto stars = std::make_shared<potential::Dehnen>(s.mass, s.r0, s.gamma);
  auto halo = std::make_shared<potential::Dehnen>(h.mass, h.r0, h.gamma);
  return ErgodicDF([stars](double r) { return stars->density_r(r); }, {stars, halo}, s.r0,
                   [stars](double r) { return stars->enclosed_mass(r); });
}

SampledSystem sample_stellar_component(const StellarComponentParams& s, const DehnenSphereParams& h,
                                       std::uint64_t seed, std::size_t n) {
  if (!(s.particle_mass > 0) || s.particle_mass > s.mass)
    throw std::invalid_argument("stellar component: particle_mass must be in (0, M]");
  const ErgodicDF df = stellar_component_df(s, h);
  SampleOptions o;
  o.n = n ? n : static_cast<std::size_t>(std::llround(s.mass_fraction * s.mass / s.particle_mass));
  o.mass_fraction = s.mass_fraction;
  o.softening = s.softening;
  o.seed = seed;
  return sample_ergodic(df, o);
}

}  // namespace gcstream::ic
