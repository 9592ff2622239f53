#pragma once
#include <cstdint>
#include <vector>

#include "support/force_check.h"
#include "util/particles.h"

namespace gcstream::test {

// Test bodies for the tree code (small N versions of the production systems).
Particles plummer_body(std::size_t n, std::uint64_t seed);
Particles dehnen_body(double gamma, std::size_t n, std::uint64_t seed);
// A King GC (n_stars x 5 Msun, 2 pc softening) 0.5 kpc from the centre of a Dehnen
// gamma = 1 subhalo (n_dm particles, 20 pc), the GC first.
Particles king_in_subhalo(std::size_t n_stars, std::size_t n_dm, std::uint64_t seed);
// An exponential disk of scale length 1 kpc and height 1 pc.
Particles thin_disk(std::size_t n, std::uint64_t seed);
// mixed_particles with groups of particles moved onto identical positions.
Particles with_coincident(std::size_t n, std::uint64_t seed);

// `count` distinct indices in [0, n) (all when count >= n), ascending.
std::vector<std::uint32_t> sample_indices(std::size_t n, std::size_t count, std::uint64_t seed);

}  // namespace gcstream::test
