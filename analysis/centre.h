#pragma once
#include <vector>

#include "util/particles.h"

namespace gcstream::analysis {

// Density centre by shrinking spheres (Power et al. 2003): the centre of mass of the
// particles within a sphere that shrinks by `shrink` each step around the previous
// centre, until it holds fewer than `min_particles`. Robust to far outliers, unlike
// the plain centre of mass.
Vec3 shrinking_sphere_centre(const Particles& p, double shrink = 0.9, std::size_t min_particles = 500);

// Radii enclosing the given mass fractions (e.g. 0.1, 0.5, 0.9) about `centre`.
std::vector<double> lagrangian_radii(const Particles& p, const Vec3& centre, const std::vector<double>& fractions);

}  // namespace gcstream::analysis
