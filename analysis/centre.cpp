#include "analysis/centre.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace gcstream::analysis {

Vec3 shrinking_sphere_centre(const Particles& p, double shrink, std::size_t min_particles) {
  if (p.size() == 0) throw std::invalid_argument("shrinking spheres: no particles");
  Vec3 c;
  double m = 0;
  for (std::size_t i = 0; i < p.size(); ++i) c += p.mass[i] * p.pos[i], m += p.mass[i];
  c *= 1 / m;
  double radius = 0;
  for (const auto& x : p.pos) radius = std::max(radius, norm(x - c));
  std::vector<std::size_t> inside(p.size());
  std::iota(inside.begin(), inside.end(), 0);
  while (inside.size() > min_particles) {
    radius *= shrink;
    std::vector<std::size_t> next;
    Vec3 s;
    double ms = 0;
    for (std::size_t i : inside)
      if (norm(p.pos[i] - c) < radius) next.push_back(i), s += p.mass[i] * p.pos[i], ms += p.mass[i];
    if (next.size() < min_particles || ms == 0) break;
    c = (1 / ms) * s;
    inside.swap(next);
  }
  return c;
}

std::vector<double> lagrangian_radii(const Particles& p, const Vec3& centre, const std::vector<double>& fractions) {
  std::vector<std::pair<double, double>> rm(p.size());
  double total = 0;
  for (std::size_t i = 0; i < p.size(); ++i) rm[i] = {norm(p.pos[i] - centre), p.mass[i]}, total += p.mass[i];
  std::sort(rm.begin(), rm.end());
  std::vector<double> out;
  for (double f : fractions) {
    double m = 0;
    double r = rm.empty() ? 0.0 : rm.back().first;
    for (const auto& [ri, mi] : rm) {
      m += mi;
      if (m >= f * total) {
        r = ri;
        break;
      }
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace gcstream::analysis
