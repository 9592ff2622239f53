// The multipole solver and the GalPot model: closed forms, Poisson's equation, DB98
// numbers, and the GalPot file reader.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "potential/analytic.h"
#include "potential/galpot.h"
#include "util/quadrature.h"

using namespace gcstream;
using namespace gcstream::potential;

namespace {

// Hernquist-profile spheroid rho = (m/r0)^-1 (1 + m/r0)^-3 (rho0 = 1), m^2 = R^2 + z^2/q^2,
// with G = 1: its potential from the classic ellipsoidal-shell integral (BT08 eq. 2.140),
// Phi = -pi G q rho0 r0^2 int_0^inf dtau (1 + m(tau)/r0)^-2 / ((tau + 1) sqrt(tau + q^2)),
// m(tau)^2 = R^2/(tau+1) + z^2/(tau+q^2); tau = tan^2(phi) keeps the integrand bounded.
double flattened_hernquist_potential(double R, double z, double q) {
  const GaussLegendre gl(20);
  const int pieces = 400;
  double sum = 0;
  for (int p = 0; p < pieces; ++p) {
    const double a = 0.5 * M_PI * p / pieces, b = 0.5 * M_PI * (p + 1) / pieces;
    for (std::size_t i = 0; i < gl.x.size(); ++i) {
      const double phi = 0.5 * (a + b) + 0.5 * (b - a) * gl.x[i];
      const double s = std::tan(phi), tau = s * s;
      const double m = std::sqrt(R * R / (tau + 1) + z * z / (tau + q * q));
      // dtau / ((tau+1) sqrt(tau+q^2)) = 2 s ds / (...), ds = dphi / cos^2 -> 2 tan / sqrt(tan^2 + q^2) dphi
      const double jac = 2 * s / std::sqrt(s * s + q * q);
      sum += 0.5 * (b - a) * gl.w[i] * jac / ((1 + m) * (1 + m));
    }
  }
  return -M_PI * q * sum;
}

// 4th-order finite-difference Laplacian of Phi at x with step h (Cartesian stencil).
double fd_laplacian(const Potential& p, const Vec3& x, double h) {
  double lap = 0;
  const Vec3 e[3] = {{h, 0, 0}, {0, h, 0}, {0, 0, h}};
  const double c = p.potential(x);
  for (const auto& d : e)
    lap += (-p.potential(x + 2 * d) + 16 * p.potential(x + d) - 30 * c + 16 * p.potential(x - d) -
            p.potential(x - 2 * d)) /
           (12 * h * h);
  return lap;
}

// rho = 1 / (m (1 + m)^3), m^2 = R^2 + z^2/q^2 (rho0 = r0 = 1).
class FlattenedHernquist final : public Density {
 public:
  explicit FlattenedHernquist(double q) : q_(q) {}
  std::string name() const override { return "flattened Hernquist"; }
  Symmetry symmetry() const override { return Symmetry::axisymmetric; }

 protected:
  double density_impl(const Vec3& x) const override {
    const double m = std::sqrt(x.x * x.x + x.y * x.y + x.z * x.z / (q_ * q_));
    return 1 / (m * (1 + m) * (1 + m) * (1 + m));
  }

 private:
  double q_;
};

// A Plummer sphere moved off the origin along x: no symmetry about the z axis.
class OffsetBlob final : public Density {
 public:
  std::string name() const override { return "offset blob"; }

 protected:
  double density_impl(const Vec3& x) const override { return Plummer(1, 1, 1).density(x - Vec3{2, 0, 0}); }
};

}  // namespace

TEST_CASE("a multipole expansion refuses a density that is not axisymmetric", "[potential][multipole]") {
  CHECK_THROWS_WITH(Multipole(std::make_shared<OffsetBlob>(), MultipoleGrid{}, 1.0),
                    Catch::Contains("offset blob is without declared symmetry") &&
                        Catch::Contains("needs an axisymmetric, z-symmetric density"));
}

TEST_CASE("multipole reproduces a spherical Dehnen sphere to 1e-7", "[potential][multipole]") {
  for (double gamma : {0.0, 1.0, 1.5}) {
    const double M = 1, r0 = 1, G = 1;
    // Built from the analytic sphere's Density (any Density serves).
    const auto rho = std::make_shared<Dehnen>(M, r0, gamma, G);
    MultipoleGrid grid;
    grid.l_max = 8;
    const Multipole mp(rho, grid, G);
    double worst_phi = 0, worst_acc = 0;
    for (double lr = -3; lr <= 3; lr += 0.037) {
      const double r = std::pow(10.0, lr);
      const Vec3 x = r * Vec3{0.48, -0.6, 0.64};  // a unit vector
      const double exact = -G * M / ((2 - gamma) * r0) * (1 - std::pow(r / (r + r0), 2 - gamma));
      const double a_exact = G * M * std::pow(r / (r + r0), 3 - gamma) / (r * r);
      Vec3 a;
      const double phi = mp.eval(x, &a);
      worst_phi = std::max(worst_phi, std::fabs(phi / exact - 1));
      worst_acc = std::max(worst_acc, std::fabs(norm(a) / a_exact - 1));
    }
    std::printf("multipole, Dehnen gamma=%.1f, r = 1e-3..1e3 r0: max rel err Phi %.2e, |a| %.2e\n", gamma, worst_phi,
                worst_acc);
    CHECK(worst_phi < 1e-7);
    CHECK(worst_acc < 1e-5);
  }
}

TEST_CASE("multipole of a q = 0.6 spheroid converges with l_max to the shell-integral potential", "[potential][multipole]") {
  const double q = 0.6;
  const auto rho = std::make_shared<FlattenedHernquist>(q);
  std::vector<std::pair<double, double>> points;
  for (double lr = -2; lr <= 2.01; lr += 0.25)
    for (double th : {0.0, 0.3, 0.7, 1.1, 1.5707963}) points.emplace_back(std::pow(10.0, lr) * std::sin(th), std::pow(10.0, lr) * std::cos(th));
  std::vector<double> exact;
  for (const auto& [R, z] : points) exact.push_back(flattened_hernquist_potential(R, z, q));
  double previous = 1;
  for (int l_max : {8, 20, 40, 80}) {
    MultipoleGrid grid;
    grid.l_max = l_max;
    const Multipole mp(rho, grid, 1.0);
    double worst = 0;
    for (std::size_t i = 0; i < points.size(); ++i)
      worst = std::max(worst, std::fabs(mp.potential({points[i].first, 0, points[i].second}) / exact[i] - 1));
    std::printf("multipole, q=0.6 Hernquist spheroid, l_max=%d: max rel err Phi %.2e (r = 0.01..100 r0)\n", l_max, worst);
    CHECK(worst < previous);
    previous = worst;
    if (l_max == 80) CHECK(worst < 1e-6);
  }
}

TEST_CASE("DB98 model 1: rotation curve, v_c(8 kpc) = 222 +- 0.5 km/s, and the local surface density", "[potential][galpot]") {
  const GalPot mw(db98_model1());
  const double radii[] = {1, 2, 4, 8, 8.5, 12, 20, 50};
  const double galpot_vc[] = {151, 186, 216, 222.1, 221.5, 217, 211, 195};  // GalPot's (docs/physics.md#host-galaxy)
  for (int i = 0; i < 8; ++i) {
    const double vc = mw.circular_speed(radii[i]);
    std::printf("DB98 v_c(%5.1f kpc) = %7.2f km/s (GalPot %.1f)\n", radii[i], vc, galpot_vc[i]);
    CHECK(vc == Approx(galpot_vc[i]).margin(1.0));
  }
  CHECK(mw.circular_speed(8.0) == Approx(222.0).margin(0.5));
  const double sigma = mw.surface_density(8.0, 1.1) * 1e-6;
  std::printf("DB98 surface density |z| < 1.1 kpc at R = 8 kpc: %.2f Msun/pc^2\n", sigma);
  CHECK(sigma > 60);
  CHECK(sigma < 80);
  // Zero at infinity: far away the potential is -G M_total / r (checked to 1%).
  const double r = 3e4;
  const double phi = mw.potential({r, 0, 0});
  const double M = -phi * r / units::G;
  std::printf("DB98 mass from Phi(%g kpc): %.3e Msun\n", r, M);
  CHECK(mw.potential({2 * r, 0, 0}) == Approx(phi / 2).epsilon(1e-2));
}

TEST_CASE("DB98 model 1 satisfies Poisson's equation to < 1e-2 relative (R 0.5-50 kpc, |z| up to 5 kpc)", "[potential][galpot]") {
  const GalPot mw(db98_model1());
  const double h = 2e-3;  // kpc: resolves the 40 pc ISM disk
  double worst = 0, worst_R = 0, worst_z = 0;
  int checked = 0;
  for (double R : {0.5, 1.0, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0, 25.0, 35.0, 50.0}) {
    for (double z : {3 * h, 0.02, 0.05, 0.1, 0.2, 0.4, 0.7, 1.0, 1.5, 2.0, 3.0, 5.0}) {
      for (double sign : {1.0, -1.0}) {
        const Vec3 x{R * 0.6, R * 0.8, sign * z};
        const double rho = mw.density(x);
        if (rho < 1e3) continue;
        const double lap = fd_laplacian(mw, x, h);
        const double err = std::fabs(lap / (4 * M_PI * units::G * rho) - 1);
        ++checked;
        if (err > worst) worst = err, worst_R = R, worst_z = sign * z;
      }
    }
  }
  std::printf("DB98 Poisson check (l_max=80, 241 nodes 1e-4..1e4 kpc, FD step %g kpc): %d points, worst rel err %.2e at "
              "R = %g, z = %g kpc\n",
              h, checked, worst, worst_R, worst_z);
  CHECK(checked > 200);
  CHECK(worst < 1e-2);
}

TEST_CASE("the GalPot text of DB98 model 1 reads back as the built-in model", "[potential][galpot]") {
  const std::string text =
      "3\n1.6549675e+09 2 0.18 0 0\n1.3188356e+08 4 0.04 4 0\n1.1828611e+08 2 1 0 0\n2\n"
      "7.1095504e+08 0.8 -2 2.9591549 3.830477 1000\n4.271185e+08 0.6 1.8 1.8 1 1.9\n";
  const auto p = parse_galpot(text, "pot.1");
  const auto ref = db98_model1();
  REQUIRE(p.disks.size() == 3);
  REQUIRE(p.spheroids.size() == 2);
  for (int i = 0; i < 3; ++i) CHECK(p.disks[i].z_d == ref.disks[i].z_d);
  CHECK(p.spheroids[0].beta == ref.spheroids[0].beta);
  const GalPot a(p), b(ref);
  CHECK(a.potential({8, 0, 0.1}) == b.potential({8, 0, 0.1}));
}

TEST_CASE("bad GalPot files are refused with the file, line and problem", "[potential][galpot]") {
  auto fails_with = [](const std::string& text, const std::string& what) {
    INFO(text);
    CHECK_THROWS_WITH(parse_galpot(text, "model.Tpot"), Catch::Contains(what));
  };
  fails_with("1\n1e9 -2 0.3 0 0\n0\n", "model.Tpot:2: disk scale length R_d must be > 0");
  fails_with("1\n1e9 2 0.3 0\n0\n", "model.Tpot:2: a disk line needs 5 numbers");
  fails_with("1\n1e9 2 abc 0 0\n0\n", "model.Tpot:2: 'abc' is not a number");
  fails_with("2\n1e9 2 0.3 0 0\n", "expected 2 disk lines, found 1");
  fails_with("0\n1\n1e8 0.8 1 4 -3 0\n", "model.Tpot:3: spheroid scale radius r0 must be > 0");
  fails_with("0\n1\n1e8 0.8 3.5 4 3 0\n", "gamma must be < 3");
  fails_with("0\n1\n1e8 0.8 1 2 3 0\n", "beta must be > 3 without a cut-off");
  fails_with("1.5\n", "model.Tpot:1: expected the number of disks");
  fails_with("0\n0\n", "no components");
  fails_with("0\n1\n1e8 0.8 1 4 3 0\n7\n", "model.Tpot:4: unexpected text");
  CHECK_THROWS_WITH(read_galpot_file("/no/such/file.Tpot"), Catch::Contains("/no/such/file.Tpot: cannot open"));
}
