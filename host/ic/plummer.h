#pragma once
#include <cstdint>

#include "util/particles.h"

namespace gcstream {

struct PlummerModel {
  double mass = 1.0;       // Msun
  double scale = 1.0;      // Plummer radius a (kpc)
  double softening = 0.0;  // per-particle Plummer softening (kpc)
  double truncation = 0.999;  // sample the inner mass fraction
};

// Equal-mass Plummer sphere in isotropic equilibrium (Aarseth, Henon & Wielen 1974),
// centre of mass at rest at the origin.
Particles sample_plummer(const PlummerModel& model, std::size_t n, double G, std::uint64_t seed);

// Total energy of the untruncated, unsoftened model: -3 pi G M^2 / (64 a).
double plummer_energy(const PlummerModel& model, double G);

}  // namespace gcstream
