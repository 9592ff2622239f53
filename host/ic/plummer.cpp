#include "ic/plummer.h"

#include <cmath>
#include <stdexcept>

#include "util/rng.h"

namespace gcstream {
namespace {

Vec3 isotropic(Rng& rng, double r) {
  const double cos_t = 2.0 * rng.uniform() - 1.0;
  const double sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
  const double phi = 2.0 * M_PI * rng.uniform();
  return {r * sin_t * std::cos(phi), r * sin_t * std::sin(phi), r * cos_t};
}

void remove_centre_of_mass(Particles& p) {
  Vec3 x, v;
  double m = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    x += p.mass[i] * p.pos[i];
    v += p.mass[i] * p.vel[i];
    m += p.mass[i];
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.pos[i] -= (1.0 / m) * x;
    p.vel[i] -= (1.0 / m) * v;
  }
}

}  // namespace

Particles sample_plummer(const PlummerModel& model, std::size_t n, double G, std::uint64_t seed) {
  if (n == 0 || model.mass <= 0 || model.scale <= 0 || model.truncation <= 0 || model.truncation >= 1)
    throw std::invalid_argument("Plummer model needs N > 0, M > 0, a > 0 and a truncation fraction in (0, 1)");
  Particles p;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Rng rng(seed, i);
    const double mfrac = model.truncation * rng.uniform_open();
    const double r = model.scale / std::sqrt(std::pow(mfrac, -2.0 / 3.0) - 1.0);
    // Speed from the DF by rejection: g(q) = q^2 (1 - q^2)^(7/2), q = v / v_esc.
    double q;
    do {
      q = rng.uniform();
    } while (0.1 * rng.uniform() > q * q * std::pow(1.0 - q * q, 3.5));
    const double v_esc = std::sqrt(2.0 * G * model.mass / std::sqrt(r * r + model.scale * model.scale));
    p.pos[i] = isotropic(rng, r);
    p.vel[i] = isotropic(rng, q * v_esc);
    p.mass[i] = model.mass / static_cast<double>(n);
    p.softening[i] = model.softening;
  }
  remove_centre_of_mass(p);
  return p;
}

double plummer_energy(const PlummerModel& model, double G) {
  return -3.0 * M_PI * G * model.mass * model.mass / (64.0 * model.scale);
}

}  // namespace gcstream
