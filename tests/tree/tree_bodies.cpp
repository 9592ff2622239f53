#include "tree_bodies.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "ic/dehnen_sphere.h"
#include "ic/king.h"
#include "ic/plummer.h"
#include "gravity/direct_reference.h"
#include "units.h"
#include "util/rng.h"

namespace gcstream::test {

Particles plummer_body(std::size_t n, std::uint64_t seed) {
  PlummerModel m;
  m.mass = 1e6;
  m.scale = 0.01;
  m.softening = 0.001;
  return sample_plummer(m, n, units::G, seed);
}

Particles dehnen_body(double gamma, std::size_t n, std::uint64_t seed) {
  ic::DehnenSphereParams d;
  d.gamma = gamma;
  return ic::sample_dehnen_sphere(d, seed, n).particles;
}

Particles king_in_subhalo(std::size_t n_stars, std::size_t n_dm, std::uint64_t seed) {
  ic::KingParams k;
  k.mass = 5.0 * static_cast<double>(n_stars);
  Particles p = ic::sample(ic::KingModel(k), seed, n_stars);
  for (auto& x : p.pos) x += Vec3{0.5, 0, 0};
  const Particles dm = dehnen_body(1.0, n_dm, seed + 1);
  for (std::size_t i = 0; i < dm.size(); ++i) p.push_back(dm.pos[i], dm.vel[i], dm.mass[i], dm.softening[i]);
  return p;
}

Particles thin_disk(std::size_t n, std::uint64_t seed) {
  Particles p;
  for (std::size_t i = 0; i < n; ++i) {
    Rng rng(seed, i);
    // Exponential surface density: R = -ln(u1 u2) (a Gamma(2) variate), scale 1 kpc.
    const double R = -std::log(rng.uniform_open() * rng.uniform_open());
    const double phi = 2 * M_PI * rng.uniform();
    const double z = 0.001 * (rng.uniform() - 0.5);
    p.push_back({R * std::cos(phi), R * std::sin(phi), z}, {}, 100.0, 0.002);
  }
  return p;
}

Particles with_coincident(std::size_t n, std::uint64_t seed) {
  Particles p = mixed_particles(n, seed);
  // Runs of 1..40 particles share one position (more than a leaf holds).
  for (std::size_t i = 0; i + 40 < n; i += 97) {
    const std::size_t run = 1 + (i * 7) % 40;
    for (std::size_t k = 1; k <= run; ++k) p.pos[i + k] = p.pos[i];
  }
  return p;
}

std::vector<std::uint32_t> sample_indices(std::size_t n, std::size_t count, std::uint64_t seed) {
  std::vector<std::uint32_t> t(n);
  std::iota(t.begin(), t.end(), 0u);
  if (count >= n) return t;
  Rng rng(seed);
  for (std::size_t i = 0; i < count; ++i) std::swap(t[i], t[i + rng.next_u64() % (n - i)]);
  t.resize(count);
  std::sort(t.begin(), t.end());
  return t;
}

}  // namespace gcstream::test
