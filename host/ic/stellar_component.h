#pragma once
#include <cstdint>

#include "ic/dehnen_sphere.h"

namespace gcstream::ic {

// The optional extended stellar component of a dwarf galaxy (docs/physics.md#stellar-halo): a
// Dehnen sphere (default gamma = 0, 1e5 Msun, r0 = 0.5 kpc) in equilibrium inside the
// combined potential of itself and the dark subhalo, by Eddington inversion of its
// density in that total potential.
struct StellarComponentParams {
  double mass = 1e5;
  double r0 = 0.5;
  double gamma = 0;
  double particle_mass = 5;
  double softening = 0.002;
  double mass_fraction = 0.995;
};

// The DF of the component in the subhalo + component potential (unsoftened).
ErgodicDF stellar_component_df(const StellarComponentParams& stars, const DehnenSphereParams& subhalo);

SampledSystem sample_stellar_component(const StellarComponentParams& stars, const DehnenSphereParams& subhalo,
                                       std::uint64_t seed, std::size_t n = 0);

}  // namespace gcstream::ic
