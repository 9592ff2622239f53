#pragma once
#include <vector>

#include "util/particles.h"

namespace gcstream::analysis {

// Conserved quantities of an isolated system.
struct Budget {
  double kinetic = 0;    // sum m v^2 / 2
  double potential = 0;  // sum m Phi / 2 (self-gravity, each pair once)
  double total() const { return kinetic + potential; }
  double virial_ratio() const { return potential != 0 ? -2.0 * kinetic / potential : 0.0; }
  Vec3 momentum;
  Vec3 angular_momentum;
};

// From particles and their self-gravity potentials Phi_i (as the force solvers return them).
Budget energy_budget(const Particles& p, const std::vector<double>& potential);

// Kinetic part, momentum and angular momentum only (no potentials needed).
Budget kinematic_budget(const Particles& p);

}  // namespace gcstream::analysis
