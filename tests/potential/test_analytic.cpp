// The closed-form potentials against formulas written out again here (in long double),
// against their own finite differences (force, Poisson's equation) and against the
// numerically integrated density. Each check prints its worst relative error.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "potential/analytic.h"
#include "units.h"

using namespace gcstream;
using namespace gcstream::potential;

namespace {

using LD = long double;
constexpr double kPi = 3.14159265358979323846;
constexpr LD kPiL = 3.141592653589793238462643383279502884L;
constexpr LD kG = units::G;

// ---- reference models ------------------------------------------------------------

// A spherical model and its textbook formulas, evaluated in long double so that the
// reference's own rounding (~1e-19) does not enter the measured errors.
struct SphRef {
  std::shared_ptr<const SphericalPotential> pot;
  double scale;        // the radius that the sampled radii are multiples of
  double inner_slope;  // rho ~ r^-slope at r -> 0 (for the innermost mass)
  std::function<LD(LD)> rho, phi, dphi, mass;  // dphi = dPhi/dr
};

SphRef point_mass_ref() {
  const LD M = 1e5;
  return {std::make_shared<PointMass>(1e5), 0.01, 0,  //
          [](LD) { return LD(0); },                  //
          [=](LD r) { return -kG * M / r; },         //
          [=](LD r) { return kG * M / (r * r); },    //
          [=](LD) { return M; }};
}

SphRef plummer_ref() {
  const LD M = 5e4, a = 0.01;
  return {std::make_shared<Plummer>(5e4, 0.01), 0.01, 0,
          [=](LD r) { return 3 * M / (4 * kPiL * a * a * a) * std::pow(1 + r * r / (a * a), LD(-2.5)); },
          [=](LD r) { return -kG * M / std::sqrt(r * r + a * a); },
          [=](LD r) { return kG * M * r / std::pow(r * r + a * a, LD(1.5)); },
          [=](LD r) { return M * r * r * r / std::pow(r * r + a * a, LD(1.5)); }};
}

// Hernquist formulas, for the Hernquist class and for Dehnen at gamma = 1.
SphRef hernquist_formulas(std::shared_ptr<const SphericalPotential> pot, LD M, LD a) {
  return {std::move(pot), double(a), 1,
          [=](LD r) { return M * a / (2 * kPiL * r * std::pow(r + a, 3)); },
          [=](LD r) { return -kG * M / (r + a); },
          [=](LD r) { return kG * M / ((r + a) * (r + a)); },
          [=](LD r) { return M * r * r / ((r + a) * (r + a)); }};
}

// Dehnen's general formulas; Phi's 1 - u^(2-gamma) is written -expm1(-(2-gamma) ln(1+r0/r)).
SphRef dehnen_general(double gamma) {
  const LD M = 1e8, r0 = 0.75, g = gamma;
  return {std::make_shared<Dehnen>(1e8, 0.75, gamma), 0.75, gamma,
          [=](LD r) {
            const LD x = r / r0;
            return (3 - g) * M / (4 * kPiL * r0 * r0 * r0) * std::pow(x, -g) * std::pow(1 + x, g - 4);
          },
          [=](LD r) {
            const LD L = std::log1p(r0 / r);
            if (g == 2) return -kG * M / r0 * L;
            return -kG * M / ((2 - g) * r0) * -std::expm1(-(2 - g) * L);
          },
          [=](LD r) { return kG * M * std::pow(r / (r + r0), 3 - g) / (r * r); },
          [=](LD r) { return M * std::pow(r / (r + r0), 3 - g); }};
}

// Dehnen with gamma = 0: rho = 3 M r0 / (4 pi (r+r0)^4), Phi = -G M (r0 + 2r) / (2 (r+r0)^2).
SphRef dehnen0_ref() {
  const LD M = 1e8, r0 = 0.75;
  return {std::make_shared<Dehnen>(1e8, 0.75, 0.0), 0.75, 0,
          [=](LD r) { return 3 * M * r0 / (4 * kPiL * std::pow(r + r0, 4)); },
          [=](LD r) { return -kG * M * (r0 + 2 * r) / (2 * (r + r0) * (r + r0)); },
          [=](LD r) { return kG * M * r / std::pow(r + r0, 3); },
          [=](LD r) { return M * std::pow(r / (r + r0), 3); }};
}

// Dehnen with gamma = 2 (Jaffe): rho = M r0 / (4 pi r^2 (r+r0)^2), Phi = (G M/r0) ln(r/(r+r0)).
SphRef jaffe_ref() {
  const LD M = 1e8, r0 = 0.75;
  return {std::make_shared<Dehnen>(1e8, 0.75, 2.0), 0.75, 2,
          [=](LD r) { return M * r0 / (4 * kPiL * r * r * (r + r0) * (r + r0)); },
          [=](LD r) { return -kG * M / r0 * std::log1p(r0 / r); },
          [=](LD r) { return kG * M / (r * (r + r0)); },
          [=](LD r) { return M * r / (r + r0); }};
}

// gamma = 2 + eps: Phi = -(G M/r0) (1 - u^p)/p with p = -eps, expanded in p L
// (L = ln(1 + r0/r)): L (1 - pL/2 + (pL)^2/6 - (pL)^3/24), exact to ~1e-30 for |eps| = 1e-9.
SphRef dehnen_near2_ref(double eps) {
  SphRef ref = dehnen_general(2 + eps);
  const LD M = 1e8, r0 = 0.75, p = -LD(eps);
  ref.phi = [=](LD r) {
    const LD L = std::log1p(r0 / r), q = p * L;
    return -kG * M / r0 * L * (1 - q / 2 + q * q / 6 - q * q * q / 24);
  };
  return ref;
}

// NFW: rho = rho_s / (x (1+x)^2), Phi = -G M_s ln(1+x)/r, M = M_s (ln(1+x) - x/(1+x)).
// The mass cancels at small x, so there it is the alternating series in x
// sum_k (-1)^k (k-1)/k x^k (not the series in x/(1+x) that the class uses).
SphRef nfw_ref() {
  const LD Ms = 2e9, rs = 5;
  const auto m = [](LD x) {
    if (x >= 1e-2L) return std::log1p(x) - x / (1 + x);
    LD sum = 0, xk = x;
    for (int k = 2; k <= 14; ++k) {
      xk *= x;
      sum += (k % 2 ? -1 : 1) * LD(k - 1) / k * xk;
    }
    return sum;
  };
  return {std::make_shared<NFW>(2e9, 5.0), 5.0, 1,
          [=](LD r) {
            const LD x = r / rs;
            return Ms / (4 * kPiL * rs * rs * rs) / (x * (1 + x) * (1 + x));
          },
          [=](LD r) { return -kG * Ms * std::log1p(r / rs) / r; },
          [=](LD r) { return kG * Ms * m(r / rs) / (r * r); },
          [=](LD r) { return Ms * m(r / rs); }};
}

std::vector<SphRef> spherical_refs() {
  std::vector<SphRef> v{point_mass_ref(), plummer_ref(),
                        hernquist_formulas(std::make_shared<Hernquist>(1e10, 2.0), 1e10, 2.0),
                        dehnen0_ref(), dehnen_general(0.5),
                        hernquist_formulas(std::make_shared<Dehnen>(1e8, 0.75, 1.0), 1e8, 0.75),
                        dehnen_general(1.5), jaffe_ref(), dehnen_general(2.5),
                        dehnen_near2_ref(-1e-9), dehnen_near2_ref(1e-9), nfw_ref()};
  return v;
}

// Miyamoto-Nagai in the Milky Way disc's shape, written out in long double.
constexpr double kMnM = 6.8e10, kMnA = 3.0, kMnB = 0.28;
struct MnRef {
  LD M = kMnM, a = kMnA, b = kMnB;
  LD phi(LD x, LD y, LD z) const {
    return -kG * M / std::sqrt(x * x + y * y + std::pow(a + std::sqrt(z * z + b * b), 2));
  }
  // -grad Phi: dPhi/dD = G M / D^2, dD/dR = R/D, dD/dz = (a + zeta)/D * z/zeta.
  void acc(LD x, LD y, LD z, LD out[3]) const {
    const LD zeta = std::sqrt(z * z + b * b), D = std::sqrt(x * x + y * y + (a + zeta) * (a + zeta));
    const LD dphi_dD = kG * M / (D * D);
    out[0] = -dphi_dD * x / D;
    out[1] = -dphi_dD * y / D;
    out[2] = -dphi_dD * (a + zeta) / D * z / zeta;
  }
  LD rho(LD x, LD y, LD z) const {
    const LD R2 = x * x + y * y, zeta = std::sqrt(z * z + b * b);
    return b * b * M / (4 * kPiL) * (a * R2 + (a + 3 * zeta) * std::pow(a + zeta, 2)) /
           (std::pow(R2 + std::pow(a + zeta, 2), LD(2.5)) * std::pow(zeta, 3));
  }
};

// ---- sampling ---------------------------------------------------------------------

std::vector<double> log_space(double lo, double hi, int per_decade) {
  std::vector<double> v;
  const int n = int(std::lround(std::log10(hi / lo) * per_decade));
  for (int i = 0; i <= n; ++i) v.push_back(lo * std::pow(10.0, double(i) / per_decade));
  return v;
}

// Axes, diagonals and a few generic directions (unit vectors).
std::vector<Vec3> directions() {
  std::vector<Vec3> v{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {0.3, -0.5, 0.8}, {-0.62, 0.71, -0.19}, {-1, 0.2, 0.05}};
  for (auto& d : v) d = (1 / norm(d)) * d;
  return v;
}

double rel(LD got, LD want) { return double(std::fabs(got - want) / std::fabs(want)); }

// max_i |a_i - b_i| / |b|: components relative to the vector's size, since a component
// can vanish.
double rel_vec(const Vec3& a, const LD b[3]) {
  const LD nb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  const LD d = std::max({std::fabs(a.x - b[0]), std::fabs(a.y - b[1]), std::fabs(a.z - b[2])});
  return double(d / nb);
}

// -grad Phi by the centred 4th-order difference along each axis.
Vec3 fd_acceleration(const Potential& p, const Vec3& x, double h) {
  const Vec3 e[3] = {{h, 0, 0}, {0, h, 0}, {0, 0, h}};
  double g[3];
  for (int i = 0; i < 3; ++i) {
    const double fm2 = p.potential(x - 2 * e[i]), fm1 = p.potential(x - e[i]);
    const double fp1 = p.potential(x + e[i]), fp2 = p.potential(x + 2 * e[i]);
    g[i] = -(fm2 - 8 * fm1 + 8 * fp1 - fp2) / (12 * h);
  }
  return {g[0], g[1], g[2]};
}

// Laplacian by the 4th-order 5-point stencil per axis, Richardson-extrapolated over
// h and h/2 to 6th order.
double fd_laplacian(const Potential& p, const Vec3& x, double h) {
  const auto lap4 = [&](double s) {
    const Vec3 e[3] = {{s, 0, 0}, {0, s, 0}, {0, 0, s}};
    const double f0 = p.potential(x);
    double sum = 0;
    for (int i = 0; i < 3; ++i) {
      sum += -p.potential(x - 2 * e[i]) + 16 * p.potential(x - e[i]) - 30 * f0 + 16 * p.potential(x + e[i]) -
             p.potential(x + 2 * e[i]);
    }
    return sum / (12 * s * s);
  };
  return (16 * lap4(h / 2) - lap4(h)) / 15;
}

// The Laplacian is measured where 4 pi G rho l^2 >= kDensityFloor |Phi| (l the local
// length the step is a fraction of). The rounding of Phi costs about 16 eps |Phi| / h^2,
// ~1e-7 of 4 pi G rho at the floor; below it rounding, not the model, would be measured,
// and the density is negligible there (the cored centres and the far tails).
constexpr double kDensityFloor = 3e-4;
constexpr double kLapStep = 0.015;  // h = 0.015 l and 0.0075 l

// Gauss-Legendre nodes and weights on [-1, 1] (Newton on the Legendre recurrence).
struct GaussLegendre {
  std::vector<double> x, w;
  explicit GaussLegendre(int n) {
    for (int i = 1; i <= n; ++i) {
      double t = std::cos(kPi * (i - 0.25) / (n + 0.5)), dp = 0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1, p1 = t;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (t * p1 - p0) / (t * t - 1);
        const double dt = p1 / dp;
        t -= dt;
        if (std::fabs(dt) < 1e-16) break;
      }
      x.push_back(t);
      w.push_back(2 / ((1 - t * t) * dp * dp));
    }
  }
};

// M(<r) = int 4 pi s^3 rho(s) dln s from s_min, in panels of 0.5 in ln s, plus the
// mass inside s_min from the inner power law rho ~ s^-slope: 4 pi s^3 rho/(3 - slope).
double integrated_mass(const SphericalPotential& p, double r, double s_min, double slope) {
  static const GaussLegendre gl(16);
  const double t0 = std::log(s_min), t1 = std::log(r);
  const int panels = int(std::ceil((t1 - t0) / 0.5));
  const double dt = (t1 - t0) / panels;
  LD sum = 0;
  for (int k = 0; k < panels; ++k) {
    const double mid = t0 + (k + 0.5) * dt;
    for (std::size_t i = 0; i < gl.x.size(); ++i) {
      const double s = std::exp(mid + 0.5 * dt * gl.x[i]);
      sum += 0.5 * dt * gl.w[i] * 4 * kPi * s * s * s * p.density_r(s);
    }
  }
  sum += 4 * kPi * s_min * s_min * s_min * p.density_r(s_min) / (3 - slope);
  return double(sum);
}

}  // namespace

// ---- 1. closed forms -------------------------------------------------------------

TEST_CASE("Spherical analytic potentials match their closed forms", "[potential][analytic]") {
  for (const auto& ref : spherical_refs()) {
    const auto& p = *ref.pot;
    // Worst errors over the 1e-3..1e3 band that is asserted, and over 1e-6..1e6.
    double core[4] = {0, 0, 0, 0}, wide[4] = {0, 0, 0, 0};  // rho, phi, acc, M(<r)
    for (double q : log_space(1e-6, 1e6, 10)) {
      for (const Vec3& d : directions()) {
        const Vec3 x = q * ref.scale * d;
        const LD r = std::sqrt(LD(x.x) * x.x + LD(x.y) * x.y + LD(x.z) * x.z);
        Vec3 acc;
        const double phi = p.eval(x, &acc);
        const LD g = -ref.dphi(r) / r, a_ref[3] = {g * x.x, g * x.y, g * x.z};
        const LD rho_ref = ref.rho(r);
        const double e[4] = {rho_ref == 0 ? std::fabs(p.density(x)) : rel(p.density(x), rho_ref),
                             rel(phi, ref.phi(r)), rel_vec(acc, a_ref), rel(p.enclosed_mass(double(r)), ref.mass(r))};
        for (int k = 0; k < 4; ++k) {
          wide[k] = std::max(wide[k], e[k]);
          if (q >= 1e-3 && q <= 1e3) core[k] = std::max(core[k], e[k]);
        }
      }
    }
    std::printf("closed forms  %-40s rho %.1e phi %.1e acc %.1e M %.1e  (1e-6..1e6: %.1e %.1e %.1e %.1e)\n",
                p.name().c_str(), core[0], core[1], core[2], core[3], wide[0], wide[1], wide[2], wide[3]);
    INFO(p.name());
    for (int k = 0; k < 4; ++k) {
      CHECK(core[k] <= 1e-12);
      CHECK(wide[k] <= 1e-13);
    }
  }
}

TEST_CASE("Miyamoto-Nagai matches its closed form", "[potential][analytic]") {
  const MiyamotoNagai mn(kMnM, kMnA, kMnB);
  const MnRef ref;
  double worst[3] = {0, 0, 0};
  std::vector<double> Rs = log_space(1e-3, 1e3, 6), zs = log_space(1e-3, 1e3, 6);
  Rs.push_back(0);
  zs.push_back(0);
  int n = 0;
  for (double R : Rs) {
    for (double zq : zs) {
      for (double sgn : {1.0, -1.0}) {
        if (R == 0 && zq == 0) continue;
        const double phi_az = 0.7 + n++ * 0.37;  // a different azimuth at each point
        const Vec3 x{R * (kMnA + kMnB) * std::cos(phi_az), R * (kMnA + kMnB) * std::sin(phi_az), sgn * zq * kMnB};
        Vec3 acc;
        const double phi = mn.eval(x, &acc);
        LD a_ref[3];
        ref.acc(x.x, x.y, x.z, a_ref);
        worst[0] = std::max(worst[0], rel(mn.density(x), ref.rho(x.x, x.y, x.z)));
        worst[1] = std::max(worst[1], rel(phi, ref.phi(x.x, x.y, x.z)));
        worst[2] = std::max(worst[2], rel_vec(acc, a_ref));
      }
    }
  }
  std::printf("closed forms  %-40s rho %.1e phi %.1e acc %.1e  (R 1e-3..1e3 (a+b), |z| 1e-3..1e3 b)\n",
              mn.name().c_str(), worst[0], worst[1], worst[2]);
  for (double w : worst) CHECK(w <= 1e-12);

  // a = 0 is the Plummer sphere of scale b.
  const MiyamotoNagai sphere(kMnM, 0.0, kMnB);
  const Plummer plummer(kMnM, kMnB);
  double worst_p = 0;
  for (double q : log_space(1e-3, 1e3, 4)) {
    for (const Vec3& d : directions()) {
      const Vec3 x = q * kMnB * d;
      const Vec3 a1 = sphere.acceleration(x), a2 = plummer.acceleration(x);
      worst_p = std::max({worst_p, rel(sphere.potential(x), plummer.potential(x)),
                          rel(sphere.density(x), plummer.density(x)), norm(a1 - a2) / norm(a2)});
    }
  }
  std::printf("closed forms  MiyamotoNagai(a=0) vs Plummer(b): worst %.1e\n", worst_p);
  CHECK(worst_p <= 1e-13);
}

TEST_CASE("Dehnen near gamma = 2 is continuous with the Jaffe model", "[potential][analytic]") {
  const Dehnen jaffe(1e8, 0.75, 2.0);
  for (double eps : {1e-12, 1e-9, 1e-6}) {
    const Dehnen lo(1e8, 0.75, 2 - eps), hi(1e8, 0.75, 2 + eps);
    for (double q : log_space(1e-3, 1e3, 4)) {
      const double r = q * 0.75, L = std::log1p(0.75 / r);
      // |dPhi/dgamma| / |Phi| is about L/2 at gamma = 2.
      CHECK(rel(lo.phi_r(r), jaffe.phi_r(r)) <= eps * L + 1e-15);
      CHECK(rel(hi.phi_r(r), jaffe.phi_r(r)) <= eps * L + 1e-15);
      if (eps >= 1e-9) {  // Phi decreases with gamma (1e-12 can be within rounding)
        CHECK(lo.phi_r(r) > jaffe.phi_r(r));
        CHECK(hi.phi_r(r) < jaffe.phi_r(r));
      }
    }
  }
}

// ---- 2. force = -grad Phi ------------------------------------------------------------

TEST_CASE("Analytic accelerations are minus the gradient of the potential", "[potential][analytic]") {
  constexpr double eta = 2e-3;  // h = eta r
  for (const auto& ref : spherical_refs()) {
    const auto& p = *ref.pot;
    double worst = 0;
    for (double q : log_space(1e-2, 1e3, 5)) {
      for (const Vec3& d : directions()) {
        const Vec3 x = q * ref.scale * d;
        const Vec3 a = p.acceleration(x);
        worst = std::max(worst, norm(fd_acceleration(p, x, eta * norm(x)) - a) / norm(a));
      }
    }
    std::printf("grad Phi      %-40s worst %.1e\n", p.name().c_str(), worst);
    INFO(p.name());
    CHECK(worst <= 1e-8);
  }

  const MiyamotoNagai mn(kMnM, kMnA, kMnB);
  double worst = 0;
  for (double R : log_space(1e-2, 1e3, 4)) {
    for (double z : {0.0, 0.1, 0.5, 1.0, 3.0, 30.0, 300.0}) {
      const Vec3 x{R * (kMnA + kMnB) * 0.6, R * (kMnA + kMnB) * 0.8, z * kMnB};
      const double l = std::min(norm(x), std::hypot(x.z, kMnB));  // the disc's vertical scale
      const Vec3 a = mn.acceleration(x);
      worst = std::max(worst, norm(fd_acceleration(mn, x, eta * l) - a) / norm(a));
    }
  }
  std::printf("grad Phi      %-40s worst %.1e\n", mn.name().c_str(), worst);
  CHECK(worst <= 1e-8);
}

// ---- 3. Poisson's equation ---------------------------------------------------------

TEST_CASE("Analytic potentials satisfy Poisson's equation", "[potential][analytic][poisson]") {
  for (const auto& ref : spherical_refs()) {
    const auto& p = *ref.pot;
    double worst = 0;
    int used = 0, skipped = 0;
    for (double q : log_space(1e-3, 1e3, 5)) {
      for (const Vec3& d : directions()) {
        const Vec3 x = q * ref.scale * d;
        const double r = norm(x), lap = fd_laplacian(p, x, kLapStep * r);
        const double four_pi_g_rho = 4 * kPi * units::G * p.density(x);
        if (dynamic_cast<const PointMass*>(&p)) {
          // Vacuum: the Laplacian vanishes against the size of each second derivative.
          worst = std::max(worst, std::fabs(lap) / (units::G * double(ref.mass(r)) / (r * r * r)));
          ++used;
        } else if (four_pi_g_rho * r * r >= kDensityFloor * std::fabs(p.potential(x))) {
          worst = std::max(worst, rel(lap, four_pi_g_rho));
          ++used;
        } else {
          ++skipped;
        }
      }
    }
    std::printf("Poisson       %-40s worst %.1e  (%d points, %d with negligible density)\n", p.name().c_str(), worst,
                used, skipped);
    INFO(p.name());
    CHECK(used > 0);
    CHECK(worst <= 1e-6);
  }

  const MiyamotoNagai mn(kMnM, kMnA, kMnB);
  double worst = 0;
  int used = 0, skipped = 0;
  for (double R : log_space(1e-3, 1e3, 4)) {
    for (double z : {0.0, 0.2, 1.0, 3.0, 10.0, 100.0}) {
      const Vec3 x{R * (kMnA + kMnB) * 0.8, -R * (kMnA + kMnB) * 0.6, z * kMnB};
      const double l = std::min(norm(x), std::hypot(x.z, kMnB));
      const double lap = fd_laplacian(mn, x, kLapStep * l), four_pi_g_rho = 4 * kPi * units::G * mn.density(x);
      if (four_pi_g_rho * l * l >= kDensityFloor * std::fabs(mn.potential(x))) {
        worst = std::max(worst, rel(lap, four_pi_g_rho));
        ++used;
      } else {
        ++skipped;
      }
    }
  }
  std::printf("Poisson       %-40s worst %.1e  (%d points, %d with negligible density)\n", mn.name().c_str(), worst,
              used, skipped);
  CHECK(used > 0);
  CHECK(worst <= 1e-6);
}

// ---- 4. enclosed mass, total mass, circular speed, half-mass radius ----------------

TEST_CASE("Enclosed mass is the integrated density", "[potential][analytic]") {
  for (const auto& ref : spherical_refs()) {
    const auto& p = *ref.pot;
    if (dynamic_cast<const PointMass*>(&p)) continue;  // a delta function
    double worst = 0, worst_vc = 0;
    for (double q : log_space(1e-3, 1e3, 3)) {
      const double r = q * ref.scale;
      worst = std::max(worst, rel(integrated_mass(p, r, 1e-10 * ref.scale, ref.inner_slope), p.enclosed_mass(r)));
      const double vc = p.circular_speed(r);
      worst_vc = std::max(worst_vc, rel(vc * vc, units::G * p.enclosed_mass(r) / r));
    }
    std::printf("M(<r)         %-40s vs integral %.1e, vc^2 vs G M/r %.1e\n", p.name().c_str(), worst, worst_vc);
    INFO(p.name());
    CHECK(worst <= 1e-10);
    CHECK(worst_vc <= 1e-12);
  }

  // Point mass: Keplerian circular speed.
  const PointMass pm(1e5);
  for (double r : {1e-4, 1.0, 1e4}) CHECK(rel(std::pow(pm.circular_speed(r), 2), units::G * 1e5 / r) <= 1e-14);
}

TEST_CASE("Total mass and far field", "[potential][analytic]") {
  const double inf = std::numeric_limits<double>::infinity();
  struct Finite {
    std::shared_ptr<const SphericalPotential> p;
    double M, scale;
  };
  const std::vector<Finite> models{{std::make_shared<PointMass>(1e5), 1e5, 0.01},
                                   {std::make_shared<Plummer>(5e4, 0.01), 5e4, 0.01},
                                   {std::make_shared<Hernquist>(1e10, 2.0), 1e10, 2.0},
                                   {std::make_shared<Dehnen>(1e8, 0.75, 0.0), 1e8, 0.75},
                                   {std::make_shared<Dehnen>(1e8, 0.75, 2.5), 1e8, 0.75}};
  for (const auto& m : models) {
    INFO(m.p->name());
    CHECK(m.p->enclosed_mass(inf) == m.M);
    CHECK(m.p->enclosed_mass(0.0) == 0.0);
    CHECK(rel(m.p->enclosed_mass(1e12 * m.scale), m.M) <= 1e-11);
    const double r = 1e8 * m.scale;  // Phi -> -G M / r
    CHECK(rel(m.p->phi_r(r), -units::G * m.M / r) <= 1e-7);
    CHECK(m.p->phi_r(inf) == 0.0);
  }
  const NFW nfw(2e9, 5.0);
  CHECK(nfw.enclosed_mass(inf) == inf);  // the NFW mass diverges
  CHECK(nfw.phi_r(inf) == 0.0);
  CHECK(rel(nfw.rho_s(), 2e9 / (4 * kPi * 125.0)) <= 1e-15);
  CHECK(rel(nfw.enclosed_mass(5.0), 2e9 * (std::log(2.0) - 0.5)) <= 1e-14);  // M(<r_s)

  // Centres: finite where the model says so, and the documented limits otherwise.
  CHECK(Plummer(5e4, 0.01).phi_r(0) == Approx(-units::G * 5e4 / 0.01).epsilon(1e-15));
  CHECK(Hernquist(1e10, 2.0).phi_r(0) == Approx(-units::G * 1e10 / 2.0).epsilon(1e-15));
  CHECK(Dehnen(1e8, 0.75, 0.0).phi_r(0) == Approx(-units::G * 1e8 / (2 * 0.75)).epsilon(1e-15));
  CHECK(Dehnen(1e8, 0.75, 1.5).phi_r(0) == Approx(-units::G * 1e8 / (0.5 * 0.75)).epsilon(1e-15));
  CHECK(Dehnen(1e8, 0.75, 2.0).phi_r(0) == -inf);
  CHECK(Dehnen(1e8, 0.75, 2.5).phi_r(0) == -inf);
  CHECK(NFW(2e9, 5.0).phi_r(0) == Approx(-units::G * 2e9 / 5.0).epsilon(1e-15));
  CHECK(PointMass(1e5).phi_r(0) == -inf);
  CHECK(Dehnen(1e8, 0.75, 0.0).density_r(0) == Approx(3e8 / (4 * kPi * std::pow(0.75, 3))).epsilon(1e-15));
  CHECK(Dehnen(1e8, 0.75, 1.0).density_r(0) == inf);
  CHECK(NFW(2e9, 5.0).dphi_dr(0) == Approx(units::G * 2e9 / (2 * 25.0)).epsilon(1e-15));
  CHECK(norm(Dehnen(1e8, 0.75, 2.5).acceleration({0, 0, 0})) == 0.0);
}

TEST_CASE("Dehnen half-mass radius", "[potential][analytic]") {
  // docs/physics.md#subhalos: 2.414 r0 for gamma = 1 (1 + sqrt 2), 3.847 r0 for gamma = 0 (1/(2^(1/3) - 1)).
  const struct {
    double gamma, quoted, exact;
  } cases[] = {{1.0, 2.414, 1 + std::sqrt(2.0)}, {0.0, 3.847, 1 / (std::cbrt(2.0) - 1)}};
  for (const auto& c : cases) {
    const Dehnen d(1e8, 0.75, c.gamma);
    const double rh = d.half_mass_radius() / 0.75;
    std::printf("half mass     %-40s r_half = %.6f r0 (docs/physics.md %.3f)\n", d.name().c_str(), rh, c.quoted);
    CHECK(std::fabs(rh - c.quoted) < 5e-4);
    CHECK(rel(rh, c.exact) <= 1e-14);
  }
  for (double gamma : {0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 2.99}) {
    const Dehnen d(1e8, 0.75, gamma);
    CHECK(rel(d.enclosed_mass(d.half_mass_radius()), 0.5e8) <= 1e-14);
  }
}

// ---- 5. parameters and names -------------------------------------------------------

TEST_CASE("Analytic potentials reject bad parameters", "[potential][analytic]") {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(Dehnen(1e8, 0.75, 3.2), "Dehnen: gamma must be in [0, 3), got 3.2");
  CHECK_THROWS_AS(Dehnen(1e8, 0.75, 3.0), std::invalid_argument);
  CHECK_THROWS_AS(Dehnen(1e8, 0.75, -0.1), std::invalid_argument);
  CHECK_THROWS_AS(Dehnen(1e8, 0.75, nan), std::invalid_argument);
  CHECK_THROWS_WITH(Dehnen(-1e8, 0.75, 1.0), "Dehnen: M must be positive and finite, got -1e8");
  CHECK_THROWS_WITH(Dehnen(1e8, 0.0, 1.0), "Dehnen: r0 must be positive and finite, got 0");
  CHECK_THROWS_WITH(PointMass(-5.0), Catch::Contains("PointMass: M"));
  CHECK_THROWS_AS(PointMass(inf), std::invalid_argument);
  CHECK_THROWS_WITH(Plummer(1e5, 0.0), Catch::Contains("Plummer: a"));
  CHECK_THROWS_WITH(Plummer(0.0, 1.0), Catch::Contains("Plummer: M"));
  CHECK_THROWS_WITH(Hernquist(1e10, -2.0), Catch::Contains("Hernquist: a"));
  CHECK_THROWS_WITH(Hernquist(nan, 2.0), Catch::Contains("Hernquist: M"));
  CHECK_THROWS_WITH(NFW(1e9, 0.0), Catch::Contains("NFW: r_s"));
  CHECK_THROWS_WITH(NFW(-1e9, 5.0), Catch::Contains("NFW: M_s"));
  CHECK_THROWS_WITH(MiyamotoNagai(6.8e10, 3.0, 0.0), Catch::Contains("MiyamotoNagai: b"));
  CHECK_THROWS_WITH(MiyamotoNagai(6.8e10, -3.0, 0.28), Catch::Contains("MiyamotoNagai: a"));
  CHECK_THROWS_WITH(MiyamotoNagai(-1.0, 3.0, 0.28), Catch::Contains("MiyamotoNagai: M"));
  CHECK_THROWS_WITH(Plummer(1e5, 1.0, 0.0), Catch::Contains("Plummer: G"));
  CHECK_NOTHROW(MiyamotoNagai(6.8e10, 0.0, 0.28));
  CHECK_NOTHROW(Dehnen(1e8, 0.75, 2.999));
}

TEST_CASE("Analytic potentials name their parameters", "[potential][analytic]") {
  CHECK(Dehnen(1e8, 0.75, 1.0).name() == "Dehnen(M=1e8, r0=0.75, gamma=1)");
  CHECK(PointMass(2.5e-3).name() == "PointMass(M=0.0025)");
  CHECK(Plummer(5e4, 0.01).name() == "Plummer(M=50000, a=0.01)");
  CHECK(Hernquist(1e10, 2.0, 1.0).name() == "Hernquist(M=1e10, a=2, G=1)");
  CHECK(NFW(1e9, 12.5).name() == "NFW(M_s=1e9, r_s=12.5)");
  CHECK(MiyamotoNagai(6.8e10, 3.0, 0.28).name() == "MiyamotoNagai(M=6.8e10, a=3, b=0.28)");
}
