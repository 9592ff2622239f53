#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "util/vec3.h"

namespace gcstream {

// Host-side particle state in double precision, structure of arrays.
// Units: kpc, km/s, Msun; softening is the Plummer length of each particle (kpc).
struct Particles {
  std::vector<Vec3> pos;
  std::vector<Vec3> vel;
  std::vector<double> mass;
  std::vector<double> softening;

  std::size_t size() const { return mass.size(); }
  void resize(std::size_t n) {
    pos.resize(n);
    vel.resize(n);
    mass.resize(n);
    softening.resize(n);
  }
  void push_back(const Vec3& x, const Vec3& v, double m, double eps) {
    pos.push_back(x);
    vel.push_back(v);
    mass.push_back(m);
    softening.push_back(eps);
  }
};

}  // namespace gcstream
