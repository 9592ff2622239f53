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
  return sample_component(stellar_component_df(s, h), "stellar component", s.mass, s.particle_mass, s.mass_fraction,
                          s.softening, seed, n);
}

}  // namespace gcstream::ic
