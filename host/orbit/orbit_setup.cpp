#include "orbit/orbit_setup.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

namespace gcstream::orbit {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Brent's root finder (zeroin) on [a, b] with fa, fb of opposite signs (or one zero);
// stops when the bracket is below ~xtol.
double brent(const std::function<double(double)>& f, double a, double b, double fa, double fb, double xtol) {
  if (fa == 0) return a;
  if (fb == 0) return b;
  double c = a, fc = fa, d = b - a, e = d;
  for (int it = 0; it < 200; ++it) {
    if ((fb > 0) == (fc > 0)) {  // keep the root between b and c
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {  // b is the best estimate
      a = b; b = c; c = a;
      fa = fb; fb = fc; fc = fa;
    }
    const double tol = 2 * DBL_EPSILON * std::abs(b) + 0.5 * xtol, m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb == 0) return b;
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {  // secant or inverse quadratic
      double p, q;
      const double s = fb / fa;
      if (a == c) {
        p = 2 * m * s;
        q = 1 - s;
      } else {
        const double qa = fa / fc, r = fb / fc;
        p = s * (2 * m * qa * (qa - r) - (b - a) * (r - 1));
        q = (qa - 1) * (r - 1) * (s - 1);
      }
      if (p > 0) q = -q; else p = -p;
      if (2 * p < std::min(3 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = e = m;
      }
    } else {
      d = e = m;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol ? d : (m > 0 ? tol : -tol);
    fb = f(b);
  }
  return b;
}

// x . v, treated as exactly zero (a start at a turning point) when negligible.
double radial_product(const PhaseSpace& w) {
  const double s = dot(w.x, w.v);
  return std::abs(s) <= 1e-12 * norm(w.x) * norm(w.v) ? 0.0 : s;
}

// Integrates up to `duration`, recording turning points until `done` says so.
std::vector<TurningPoint> scan(const potential::Potential& pot, const PhaseSpace& start, double duration,
                               const OrbitOptions& opts,
                               const std::function<bool(const std::vector<TurningPoint>&)>& done) {
  std::vector<TurningPoint> out;
  if (duration == 0 || done(out)) return out;
  PhaseSpace prev = start;
  double t_prev = 0, s_prev = radial_product(start);
  auto monitor = [&](double t, const PhaseSpace& w) {
    if (t == 0) return true;
    const double s = dot(w.x, w.v);
    const bool peri = s_prev < 0 && s >= 0, apo = s_prev > 0 && s <= 0;
    if (peri || apo) {
      // x . v along this step, by re-integrating from its start; the step's own end
      // values bracket the zero.
      const PhaseSpace from = prev;
      auto g = [&](double tau) {
        const PhaseSpace u = integrate(pot, from, tau, opts);
        return dot(u.x, u.v);
      };
      const double h = t - t_prev;
      const double tau = brent(g, 0.0, h, s_prev, s, 1e-13 * std::abs(h));
      const PhaseSpace u = tau == h ? w : integrate(pot, from, tau, opts);
      out.push_back({t_prev + tau, u, norm(u.x), peri});
    }
    prev = w;
    t_prev = t;
    s_prev = s;
    return !done(out);
  };
  integrate_until(pot, start, duration, monitor, opts);
  return out;
}

}  // namespace

Vec3 circular_velocity_vector(const potential::Potential& pot, const Vec3& position, const Vec3& tangent) {
  const double r = norm(position), tn = norm(tangent);
  if (!(r > 0) || !std::isfinite(r)) throw std::invalid_argument("circular_velocity_vector: position must be non-zero and finite");
  if (!(tn > 0) || !std::isfinite(tn)) throw std::invalid_argument("circular_velocity_vector: tangent must be non-zero and finite");
  const Vec3 u = (1.0 / r) * position;
  const Vec3 t_perp = tangent - dot(tangent, u) * u;
  const double tp = norm(t_perp);
  if (!(tp > 1e-12 * tn)) throw std::invalid_argument("circular_velocity_vector: tangent is parallel to the position");
  const double a_r = dot(pot.acceleration(position), u);
  if (!(a_r < 0))
    throw std::invalid_argument("circular_velocity_vector: the radial force at r = " + std::to_string(r) +
                                " kpc is not attractive");
  return (std::sqrt(-r * a_r) / tp) * t_perp;
}

std::vector<TurningPoint> turning_points(const potential::Potential& pot, const PhaseSpace& start, double duration,
                                         const OrbitOptions& opts, std::size_t max_count) {
  return scan(pot, start, duration, opts, [max_count](const std::vector<TurningPoint>& tp) { return tp.size() >= max_count; });
}

Apsides find_apsides(const potential::Potential& pot, const PhaseSpace& start, double max_duration,
                     const OrbitOptions& opts) {
  if (!(max_duration > 0) || !std::isfinite(max_duration))
    throw std::invalid_argument("find_apsides: max_duration must be finite and > 0");
  bool have_peri = false, have_apo = false;
  Apsides a{0, 0, 0, 0};
  if (radial_product(start) == 0) {
    // At a turning point already: d(x.v)/dt = v^2 + x.a says which one.
    const double r = norm(start.x);
    const bool peri = dot(start.v, start.v) + dot(start.x, pot.acceleration(start.x)) >= 0;
    (peri ? a.r_peri : a.r_apo) = r;
    (peri ? have_peri : have_apo) = true;
  }
  const auto tps = scan(pot, start, max_duration, opts, [&](const std::vector<TurningPoint>& tp) {
    for (const auto& p : tp) {
      if (p.pericentre && !have_peri) { have_peri = true; a.r_peri = p.r; a.t_peri = p.t; }
      if (!p.pericentre && !have_apo) { have_apo = true; a.r_apo = p.r; a.t_apo = p.t; }
    }
    return have_peri && have_apo;
  });
  if (!have_peri || !have_apo)
    throw std::runtime_error(std::string("find_apsides: no ") + (have_peri ? "apocentre" : "pericentre") +
                             " within max_duration = " + std::to_string(max_duration));
  return a;
}

EccentricOrbit eccentric_orbit(const potential::Potential& pot, const Vec3& apocentre, const Vec3& tangent, double e,
                               const OrbitOptions& opts) {
  if (!std::isfinite(e) || e < 0 || e >= 1)
    throw std::invalid_argument("eccentric_orbit: eccentricity e = " + std::to_string(e) + " must be in [0, 1)");
  const Vec3 vc_vec = circular_velocity_vector(pot, apocentre, tangent);  // validates position, tangent
  const double r = norm(apocentre), vc = norm(vc_vec);
  const Vec3 dir = (1.0 / vc) * vc_vec;
  if (e == 0) return {{apocentre, vc_vec}, r, r, 0.0};

  // Below v_circ the start is the apocentre and the first turning point the pericentre;
  // its radius rises monotonically from 0 (radial orbit) to r (circular). Half a radial
  // period is under a circular period for any realistic profile: allow two.
  const double target = r * (1 - e) / (1 + e), max_duration = 2 * (2 * kPi * r / vc);
  auto r_peri = [&](double v) {
    const auto tp = turning_points(pot, {apocentre, v * dir}, max_duration, opts, 1);
    if (tp.empty()) throw std::runtime_error("eccentric_orbit: no pericentre within two circular periods");
    return tp.front().r;
  };
  const double v = brent([&](double s) { return r_peri(s) - target; }, 0.0, vc, -target, r - target, 1e-12 * vc);
  const double rp = r_peri(v);
  return {{apocentre, v * dir}, rp, r, (r - rp) / (r + rp)};
}

Vec3 random_unit_vector(Rng& rng) {
  // Archimedes: z uniform in [-1, 1] and an independent uniform azimuth.
  const double z = 2 * rng.uniform() - 1, phi = 2 * kPi * rng.uniform();
  const double s = std::sqrt(std::max(0.0, 1 - z * z));
  return {s * std::cos(phi), s * std::sin(phi), z};
}

Vec3 random_perpendicular(Rng& rng, const Vec3& n) {
  const double nn = norm(n);
  if (!(nn > 0) || !std::isfinite(nn)) throw std::invalid_argument("random_perpendicular: n must be non-zero and finite");
  const Vec3 u = (1.0 / nn) * n;
  // An orthonormal basis of the plane, from the axis least aligned with n.
  const Vec3 axis = std::abs(u.x) <= std::abs(u.y) && std::abs(u.x) <= std::abs(u.z) ? Vec3{1, 0, 0}
                    : std::abs(u.y) <= std::abs(u.z)                                 ? Vec3{0, 1, 0}
                                                                                     : Vec3{0, 0, 1};
  Vec3 e1 = cross(u, axis);
  e1 *= 1.0 / norm(e1);
  const Vec3 e2 = cross(u, e1);
  const double phi = 2 * kPi * rng.uniform();
  return std::cos(phi) * e1 + std::sin(phi) * e2;
}

}  // namespace gcstream::orbit
