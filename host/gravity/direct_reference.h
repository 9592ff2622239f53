#pragma once
#include <cstdint>
#include <vector>

#include "util/particles.h"

namespace gcstream {

// Double-precision host reference for softened direct summation, the yardstick for
// every force kernel: eps_ij = (eps_i + eps_j)/2, self-interaction excluded.
struct ReferenceForces {
  std::vector<Vec3> acc;
  std::vector<double> pot;
};

// Forces on `targets` (all particles when empty), in that order.
ReferenceForces direct_sum_reference(const Particles& p, double G, const std::vector<std::uint32_t>& targets = {});

}  // namespace gcstream
