#pragma once
// Seeded synthetic streams with known answers for the analysis tests: stars on an arc
// of a circular orbit with a Gaussian transverse spread and velocity dispersion, and
// Plummer clumps (a GC remnant, a subhalo with its micro-galaxy).
#include <cmath>
#include <random>

#include "analysis/stream_analysis.h"
#include "io/snapshot.h"
#include "units.h"

namespace gcstream::test {

struct ArcSpec {
  double radius = 60;                    // kpc, galactocentric
  Vec3 e1{0, 1, 0}, e2{0.5, 0, 0.8660254037844386};  // orthonormal basis of the orbital plane
  double theta0 = 1.2, theta1 = 2.2;     // rad along the orbit
  double transverse_kpc = 0.1;           // Gaussian sigma in each direction perpendicular to the arc
  double sigma_v = 0;                    // km/s, isotropic Gaussian
  double speed = 200;                    // km/s along the arc at the arc's middle
  double speed_gradient = 0;             // d ln v / d theta: an along-stream L_z and v_los gradient
  std::size_t n = 20000;
  unsigned seed = 1;
};

inline void add_particle(io::Snapshot& s, const Vec3& x, const Vec3& v, double m, io::Component c) {
  s.particles.push_back(x, v, m, 0.002);
  s.ids.push_back(s.ids.size() + 1);
  s.components.push_back(c);
}

inline io::Snapshot make_arc_stream(const ArcSpec& a, io::Snapshot s = {}) {
  std::mt19937_64 rng(a.seed);
  std::uniform_real_distribution<double> uniform(a.theta0, a.theta1);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const Vec3 normal = cross(a.e1, a.e2);
  const double mid = 0.5 * (a.theta0 + a.theta1);
  for (std::size_t i = 0; i < a.n; ++i) {
    const double t = uniform(rng);
    const Vec3 radial = std::cos(t) * a.e1 + std::sin(t) * a.e2;
    const Vec3 tangent = -std::sin(t) * a.e1 + std::cos(t) * a.e2;
    const Vec3 x = a.radius * radial + a.transverse_kpc * (gauss(rng) * radial + gauss(rng) * normal);
    const Vec3 v = a.speed * (1 + a.speed_gradient * (t - mid)) * tangent +
                   a.sigma_v * Vec3{gauss(rng), gauss(rng), gauss(rng)};
    add_particle(s, x, v, 5.0, io::Component::cluster);
  }
  return s;
}

// An isotropic Plummer sphere in equilibrium (Aarseth, Henon & Wielen 1974 sampling),
// moving with `velocity`; `mass` is the total of its `n` particles.
inline void add_plummer(io::Snapshot& s, const Vec3& centre, const Vec3& velocity, double mass, double a,
                        std::size_t n, io::Component c, unsigned seed, double potential_mass = 0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // Tracers (potential_mass > mass) move in the potential of a heavier Plummer sphere.
  const double m_pot = potential_mass > 0 ? potential_mass : mass;
  auto direction = [&] {
    const double z = 2 * u(rng) - 1, phi = 2 * M_PI * u(rng), q = std::sqrt(1 - z * z);
    return Vec3{q * std::cos(phi), q * std::sin(phi), z};
  };
  for (std::size_t i = 0; i < n; ++i) {
    double r;
    do r = a / std::sqrt(std::pow(u(rng), -2.0 / 3.0) - 1); while (r > 20 * a);
    double q, g;
    do q = u(rng), g = 0.1 * u(rng); while (g > q * q * std::pow(1 - q * q, 3.5));
    const double v_esc = std::sqrt(2 * units::G * m_pot / std::sqrt(r * r + a * a));
    add_particle(s, centre + r * direction(), velocity + q * v_esc * direction(), mass / n, c);
  }
}

// The default analysis with the default observer (v_c(R0) of DB98 model 1 fixed, so the
// tests do not build the host potential).
inline analysis::AnalysisOptions default_analysis() {
  analysis::AnalysisOptions o;
  o.observer = analysis::schoenrich2010_observer(222.06);
  return o;
}

}  // namespace gcstream::test
