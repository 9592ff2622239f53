#pragma once
#include <cstdint>

#include "ic/eddington.h"

namespace gcstream::ic {

// A Dehnen (1993) sphere in isotropic equilibrium in its own potential, sampled from
// its Eddington DF out to the radius enclosing `mass_fraction` of M0.
struct DehnenSphereParams {
  double mass = 1e8;     // M0, Msun
  double r0 = 0.75;      // kpc
  double gamma = 1;      // inner slope, [0, 3)
  double particle_mass = 750;
  double softening = 0.02;  // kpc
  double mass_fraction = 0.995;
  // With softening > 0, draw speeds from the Eddington DF of the density in its
  // *softened* potential, so the N-body realisation starts in equilibrium.
  bool softened_df = true;
};

// n = 0: as many particles as mass_fraction * M0 / particle_mass.
SampledSystem sample_dehnen_sphere(const DehnenSphereParams& params, std::uint64_t seed, std::size_t n = 0);

// The Eddington DF of the sphere (self-consistent; in the softened potential when
// params.softened_df and softening > 0), for tests and set-up.
ErgodicDF dehnen_df(const DehnenSphereParams& params);

}  // namespace gcstream::ic
