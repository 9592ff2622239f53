#pragma once
#include <cstdint>

#include "ic/king.h"
#include "util/particles.h"

namespace gcstream::ic {

// A King cluster realised for a softened N-body code: positions from the King density,
// speeds from the Eddington DF of that density in its softened potential (softening
// from the params). With 2 pc softening and r_K = 26 pc the plain King DF is ~2% too
// hot for the softened forces and the cluster expands by ~5% at its half-mass radius
// within two dynamical times; this one starts in equilibrium. Falls back to the plain
// King DF when the softening is zero.
Particles sample_king_softened(const KingModel& model, std::uint64_t seed, std::size_t n = 0);

}  // namespace gcstream::ic
