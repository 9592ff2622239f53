// Single-orbit integration (DOP853) and orbit set-up helpers, against analytic orbits.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "orbit/orbit_integrator.h"
#include "orbit/orbit_setup.h"
#include "potential/potential.h"
#include "units.h"
#include "util/rng.h"

using namespace gcstream;
using namespace gcstream::orbit;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double G = units::G;

// Test potentials defined here so these tests stand alone.
class Kepler final : public potential::SphericalPotential {
 public:
  explicit Kepler(double M) : M_(M) {}
  std::string name() const override { return "kepler"; }
  double phi_r(double r) const override { return -G * M_ / r; }
  double dphi_dr(double r) const override { return G * M_ / (r * r); }
  double density_r(double) const override { return 0; }
  double enclosed_mass(double) const override { return M_; }

 private:
  double M_;
};

class Plummer final : public potential::SphericalPotential {
 public:
  Plummer(double M, double a) : M_(M), a_(a) {}
  std::string name() const override { return "plummer"; }
  double phi_r(double r) const override { return -G * M_ / std::sqrt(r * r + a_ * a_); }
  double dphi_dr(double r) const override { return G * M_ * r / std::pow(r * r + a_ * a_, 1.5); }
  double density_r(double r) const override {
    return 3 * M_ / (4 * kPi * a_ * a_ * a_) * std::pow(1 + r * r / (a_ * a_), -2.5);
  }
  double enclosed_mass(double r) const override { return M_ * r * r * r / std::pow(r * r + a_ * a_, 1.5); }

 private:
  double M_, a_;
};

class MiyamotoNagai final : public potential::Potential {
 public:
  MiyamotoNagai(double M, double a, double b) : M_(M), a_(a), b_(b) {}
  std::string name() const override { return "miyamoto-nagai"; }

 protected:
  double eval_impl(const Vec3& x, Vec3* acc) const override {
    const double zb = std::sqrt(x.z * x.z + b_ * b_), s = a_ + zb;
    const double D = std::sqrt(x.x * x.x + x.y * x.y + s * s);
    if (acc) {
      const double k = -G * M_ / (D * D * D);
      *acc = {k * x.x, k * x.y, k * x.z * s / zb};
    }
    return -G * M_ / D;
  }
  double density_impl(const Vec3& x) const override {
    const double R2 = x.x * x.x + x.y * x.y, zb = std::sqrt(x.z * x.z + b_ * b_), s = a_ + zb;
    const double D2 = R2 + s * s;
    return b_ * b_ * M_ / (4 * kPi) * (a_ * R2 + (a_ + 3 * zb) * s * s) / (std::pow(D2, 2.5) * zb * zb * zb);
  }

 private:
  double M_, a_, b_;
};

double rel_dist(const PhaseSpace& a, const PhaseSpace& b) {
  return std::max(norm(a.x - b.x) / norm(b.x), norm(a.v - b.v) / norm(b.v));
}

// A generic, inclined bound Kepler orbit and its elements.
struct KeplerCase {
  double M = 1e11;
  PhaseSpace start{{8.0, 2.0, 3.0}, {-20.0, 150.0, 60.0}};
  double a, e, period;
  KeplerCase() {
    const double GM = G * M, E = 0.5 * dot(start.v, start.v) - GM / norm(start.x);
    const double L = norm(cross(start.x, start.v));
    a = -GM / (2 * E);
    e = std::sqrt(1 - L * L / (GM * a));
    period = 2 * kPi * std::sqrt(a * a * a / GM);
  }
};

}  // namespace

TEST_CASE("Kepler ellipse: conservation, period, reversibility", "[orbit]") {
  const KeplerCase k;
  const Kepler pot(k.M);
  const double E0 = energy(pot, k.start);
  const Vec3 L0 = angular_momentum(k.start);
  std::printf("kepler: a = %.6f kpc, e = %.6f, period = %.6f\n", k.a, k.e, k.period);
  REQUIRE(k.e > 0.3);

  double dE = 0, dL = 0;
  std::size_t steps = 0;
  const PhaseSpace end = integrate(pot, k.start, 100 * k.period, {}, [&](double, const PhaseSpace& w) {
    dE = std::max(dE, std::abs(energy(pot, w) / E0 - 1));
    dL = std::max(dL, norm(angular_momentum(w) - L0) / norm(L0));
    ++steps;
  });
  const double d100 = rel_dist(end, k.start);
  std::printf("kepler 100 orbits: %zu steps, max |dE/E| = %.3e, max |dL|/L = %.3e, return error %.3e\n", steps, dE,
              dL, d100);
  CHECK(dE < 1e-10);
  CHECK(dL < 1e-10);
  CHECK(d100 < 1e-7);

  const double d1 = rel_dist(integrate(pot, k.start, k.period), k.start);
  std::printf("kepler one period: return error %.3e\n", d1);
  CHECK(d1 < 1e-8);

  // Backwards: 100 orbits back from the end, and one period back from the start.
  const double dback = rel_dist(integrate(pot, end, -100 * k.period), k.start);
  const double dminus = rel_dist(integrate(pot, k.start, -k.period), k.start);
  std::printf("kepler backwards: 100 orbits back %.3e, -1 period %.3e\n", dback, dminus);
  CHECK(dback < 1e-7);
  CHECK(dminus < 1e-8);

  // Equally spaced samples land on their times: the last one is one period.
  const auto s = sample_orbit(pot, k.start, k.period, 17);
  REQUIRE(s.size() == 17);
  CHECK(s.front().t == 0);
  CHECK(s.back().t == k.period);
  CHECK(s[8].t == Approx(k.period / 2).epsilon(1e-15));
  double ds = 0;
  for (const auto& p : s) ds = std::max(ds, std::abs(energy(pot, p.w) / E0 - 1));
  const double dlast = rel_dist(s.back().w, k.start);
  std::printf("kepler samples: max |dE/E| = %.3e, last sample vs start %.3e\n", ds, dlast);
  CHECK(ds < 1e-11);
  CHECK(dlast < 1e-8);
}

TEST_CASE("circular_velocity_vector gives circular orbits", "[orbit]") {
  const auto max_dr = [](const potential::Potential& pot, const PhaseSpace& w, double T) {
    const double r0 = norm(w.x);
    double d = 0;
    for (const auto& s : sample_orbit(pot, w, T, 401)) d = std::max(d, std::abs(norm(s.w.x) / r0 - 1));
    integrate(pot, w, T, {}, [&](double, const PhaseSpace& u) { d = std::max(d, std::abs(norm(u.x) / r0 - 1)); });
    return d;
  };

  SECTION("Plummer sphere, inclined orbit") {
    const Plummer pot(1e12, 20.0);
    const Vec3 x{30.0, -40.0, 20.0};
    const Vec3 v = circular_velocity_vector(pot, x, {1.0, 1.0, 1.0});
    CHECK(std::abs(dot(v, x)) < 1e-12 * norm(v) * norm(x));
    const double r = norm(x), vc = std::sqrt(G * 1e12 * r * r / std::pow(r * r + 400.0, 1.5));
    CHECK(norm(v) == Approx(vc).epsilon(1e-14));
    const double d = max_dr(pot, {x, v}, 10 * 2 * kPi * r / vc);
    std::printf("circular Plummer r = %.3f: v = %.6f km/s, max |dr/r| over 10 orbits = %.3e\n", r, norm(v), d);
    CHECK(d < 1e-9);
  }
  SECTION("Miyamoto-Nagai plane") {
    const MiyamotoNagai pot(1e11, 3.0, 0.3);
    const Vec3 x{8.0 * std::cos(0.3), 8.0 * std::sin(0.3), 0.0};
    const Vec3 v = circular_velocity_vector(pot, x, {-std::sin(0.3), std::cos(0.3), 0.0});
    CHECK(norm(v) == Approx(pot.circular_speed(8.0)).epsilon(1e-14));
    const double d = max_dr(pot, {x, v}, 10 * 2 * kPi * 8.0 / norm(v));
    std::printf("circular Miyamoto-Nagai R = 8: v = %.6f km/s, max |dR/R| over 10 orbits = %.3e\n", norm(v), d);
    CHECK(d < 1e-9);
  }
}

TEST_CASE("apsides of a Kepler orbit are a(1 -+ e)", "[orbit]") {
  const KeplerCase k;
  const Kepler pot(k.M);
  const Apsides a = find_apsides(pot, k.start, 2 * k.period);
  const double ep = a.r_peri / (k.a * (1 - k.e)) - 1, ea = a.r_apo / (k.a * (1 + k.e)) - 1;
  std::printf("kepler apsides: r_peri = %.12f (rel err %.2e), r_apo = %.12f (rel err %.2e)\n", a.r_peri, ep, a.r_apo,
              ea);
  CHECK(std::abs(ep) < 1e-9);
  CHECK(std::abs(ea) < 1e-9);
  // Pericentre and apocentre are half a period apart.
  CHECK(std::abs(std::abs(a.t_apo - a.t_peri) / (k.period / 2) - 1) < 1e-8);

  // Successive turning points alternate and repeat each period.
  const auto tp = turning_points(pot, k.start, 3 * k.period);
  REQUIRE(tp.size() == 6);
  for (std::size_t i = 1; i < tp.size(); ++i) CHECK(tp[i].pericentre != tp[i - 1].pericentre);
  CHECK(std::abs((tp[2].t - tp[0].t) / k.period - 1) < 1e-8);
}

TEST_CASE("eccentric_orbit reproduces the eccentricity at apocentre", "[orbit]") {
  const Plummer pot(1e12, 20.0);
  Rng rng(2024);
  for (double e : {0.1, 0.5, 0.9}) {
    const Vec3 n = random_unit_vector(rng);
    const Vec3 x = 60.0 * n, t = random_perpendicular(rng, n);
    const EccentricOrbit o = eccentric_orbit(pot, x, t, e);
    const double e_ach = (o.r_apo - o.r_peri) / (o.r_apo + o.r_peri);
    // Independent check: the apsides of the returned orbit.
    OrbitOptions loose;
    loose.rtol = 1e-11;  // a different integration path from the one eccentric_orbit used
    const Apsides a = find_apsides(pot, o.start, 10 * 2 * kPi * 60.0 / pot.circular_speed(60.0), loose);
    const double e_chk = (a.r_apo - a.r_peri) / (a.r_apo + a.r_peri);
    // And from the integrals of motion: Phi(r_peri) + L^2/(2 r_peri^2) = E at the target r_peri.
    const double E = energy(pot, o.start), L = norm(angular_momentum(o.start));
    const double rp = 60.0 * (1 - e) / (1 + e);
    const double resid = (pot.phi_r(rp) + L * L / (2 * rp * rp) - E) / std::abs(E);
    const double vr = dot(o.start.x, o.start.v) / (norm(o.start.x) * norm(o.start.v));
    std::printf("eccentric e = %.1f: v = %.9f km/s (v_c = %.6f), r_peri = %.9f, r_apo = %.9f, e - target = %.2e, "
                "re-measured e - target = %.2e, energy residual at r_peri = %.2e, v_r/v = %.1e\n",
                e, norm(o.start.v), pot.circular_speed(60.0), o.r_peri, o.r_apo, e_ach - e, e_chk - e, resid, vr);
    CHECK(std::abs(resid) < 1e-10);
    CHECK(o.r_apo == Approx(60.0).epsilon(1e-14));
    CHECK(std::abs(o.e - e) < 1e-6);
    CHECK(std::abs(e_ach - e) < 1e-6);
    CHECK(std::abs(e_chk - e) < 1e-6);
    CHECK(a.r_apo == Approx(60.0).epsilon(1e-9));
    CHECK(std::abs(vr) < 1e-12);
    CHECK(norm(o.start.v) < pot.circular_speed(60.0));
  }
  const EccentricOrbit c = eccentric_orbit(pot, {60.0, 0, 0}, {0, 0, 1}, 0.0);
  CHECK(norm(c.start.v) == Approx(pot.circular_speed(60.0)).epsilon(1e-14));
  CHECK(c.e == 0);
}

TEST_CASE("random directions", "[orbit]") {
  Rng rng(7, 3);
  const int N = 100000;
  Vec3 mean;
  double z2 = 0, worst_norm = 0;
  for (int i = 0; i < N; ++i) {
    const Vec3 u = random_unit_vector(rng);
    mean += u;
    z2 += u.z * u.z;
    worst_norm = std::max(worst_norm, std::abs(norm(u) - 1));
  }
  mean *= 1.0 / N;
  z2 /= N;
  const double s_mean = std::sqrt(1.0 / 3 / N), s_z2 = std::sqrt(4.0 / 45 / N);
  std::printf("random_unit_vector: mean = (%.2e, %.2e, %.2e) [sigma %.2e], <z^2> - 1/3 = %.2e [sigma %.2e]\n", mean.x,
              mean.y, mean.z, s_mean, z2 - 1.0 / 3, s_z2);
  CHECK(std::abs(mean.x) < 4 * s_mean);
  CHECK(std::abs(mean.y) < 4 * s_mean);
  CHECK(std::abs(mean.z) < 4 * s_mean);
  CHECK(std::abs(z2 - 1.0 / 3) < 4 * s_z2);
  CHECK(worst_norm < 1e-14);

  // Perpendicular directions: orthogonal, unit, and isotropic in the plane.
  double worst_dot = 0;
  Vec3 pm;
  const Vec3 n{0.3, -2.0, 0.7};
  for (int i = 0; i < N; ++i) {
    const Vec3 m = random_unit_vector(rng);
    const Vec3 p = random_perpendicular(rng, 5.0 * m);
    worst_dot = std::max({worst_dot, std::abs(dot(p, m)), std::abs(norm(p) - 1)});
    pm += random_perpendicular(rng, n);
  }
  pm *= 1.0 / N;
  const double s_pm = std::sqrt(0.5 / N);
  std::printf("random_perpendicular: max |p.n|, ||p|-1| = %.2e; mean in a fixed plane |m| = %.2e [sigma %.2e]\n",
              worst_dot, norm(pm), s_pm);
  CHECK(worst_dot < 1e-14);
  CHECK(norm(pm) < 4 * s_pm * std::sqrt(2.0));
}

TEST_CASE("orbit helpers reject bad input", "[orbit]") {
  const Plummer pot(1e12, 20.0);
  const Vec3 x{60, 0, 0}, t{0, 1, 0};
  CHECK_THROWS_AS(eccentric_orbit(pot, x, t, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(eccentric_orbit(pot, x, t, -0.1), std::invalid_argument);
  CHECK_THROWS_AS(eccentric_orbit(pot, x, t, std::nan("")), std::invalid_argument);
  CHECK_THROWS_AS(eccentric_orbit(pot, {0, 0, 0}, t, 0.5), std::invalid_argument);
  CHECK_THROWS_AS(eccentric_orbit(pot, x, {2, 0, 0}, 0.5), std::invalid_argument);
  CHECK_THROWS_AS(circular_velocity_vector(pot, x, {0, 0, 0}), std::invalid_argument);
  CHECK_THROWS_WITH(eccentric_orbit(pot, x, t, 1.5), Catch::Contains("[0, 1)"));
  Rng rng(1);
  CHECK_THROWS_AS(random_perpendicular(rng, {0, 0, 0}), std::invalid_argument);

  const PhaseSpace w{x, {0, 150, 0}};
  OrbitOptions bad;
  bad.rtol = 0;
  CHECK_THROWS_AS(integrate(pot, w, 1.0, bad), std::invalid_argument);
  CHECK_THROWS_AS(integrate(pot, {{std::nan(""), 0, 0}, {0, 1, 0}}, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(sample_orbit(pot, w, 1.0, 0), std::invalid_argument);
  CHECK_THROWS_AS(find_apsides(pot, w, -1.0), std::invalid_argument);
  OrbitOptions few;
  few.max_steps = 10;
  CHECK_THROWS_AS(integrate(pot, w, 100.0, few), std::runtime_error);
  // A nearly circular orbit never reaches its pericentre in a tenth of a period.
  CHECK_THROWS_AS(find_apsides(pot, {x, {0, 100, 0}}, 0.01), std::runtime_error);
}
