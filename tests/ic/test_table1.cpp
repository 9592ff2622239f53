// The isotropic Jeans dispersion against closed forms (Hernquist 1990 eq. 10, Plummer),
// the subhalo presets, and the paper's Table 1 columns from the closed-form models.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "config/subhalo_presets.h"
#include "ic/jeans.h"
#include "potential/analytic.h"
#include "units.h"

using namespace gcstream;

namespace {

// Hernquist (1990) eq. 10 in long double: the two terms cancel to ~1/(5x) of their size
// ~x^3 at large x = r/a, so double would lose ~9 digits at x = 100.
double hernquist_sigma_r(double M, double a, double r) {
  const long double x = r / a;
  const long double bracket = 12 * x * std::pow(1 + x, 3) * std::log1p(1 / x) -
                              x / (1 + x) * (25 + 52 * x + 42 * x * x + 12 * x * x * x);
  return std::sqrt(static_cast<double>(units::G * M / (12 * a) * bracket));
}

}  // namespace

TEST_CASE("Jeans sigma_r of a Hernquist sphere matches Hernquist (1990) eq. 10", "[ic][table1]") {
  const double M = 1e9, a = 1.6;
  const potential::Dehnen dehnen(M, a, 1);
  const potential::Hernquist hernquist(M, a);
  double worst = 0;
  for (double x = 1e-2; x <= 1e2 * 1.0001; x *= std::pow(10.0, 0.25)) {
    const double exact = hernquist_sigma_r(M, a, x * a);
    worst = std::max({worst, std::fabs(ic::jeans_sigma_r(dehnen, x * a) / exact - 1),
                      std::fabs(ic::jeans_sigma_r(hernquist, x * a) / exact - 1)});
  }
  std::printf("Jeans vs Hernquist eq. 10, r/a in 1e-2..1e2: worst relative error %.2e\n", worst);
  CHECK(worst < 1e-8);
}

TEST_CASE("Jeans sigma_r of a Plummer sphere matches G M / (6 sqrt(r^2 + a^2))", "[ic][table1]") {
  const double M = 1e5, a = 0.01;
  const potential::Plummer plummer(M, a);
  double worst = 0;
  for (double x = 1e-2; x <= 1e2 * 1.0001; x *= std::pow(10.0, 0.25)) {
    const double r = x * a, exact = std::sqrt(units::G * M / (6 * std::sqrt(r * r + a * a)));
    worst = std::max(worst, std::fabs(ic::jeans_sigma_r(plummer, r) / exact - 1));
  }
  std::printf("Jeans vs Plummer closed form, r/a in 1e-2..1e2: worst relative error %.2e\n", worst);
  CHECK(worst < 1e-8);
}

TEST_CASE("Jeans sigma_r: a tracer in a separate potential, truncation, bad input", "[ic][table1]") {
  // A Plummer tracer in the potential of its own mass gives the self-consistent value.
  const potential::Plummer plummer(1e5, 0.01);
  const auto rho = [&](double r) { return plummer.density_r(r); };
  CHECK(ic::jeans_sigma_r(rho, plummer, 0.02) == Approx(ic::jeans_sigma_r(plummer, 0.02)).epsilon(1e-14));
  // A point-mass potential: rho ~ r^-4 gives sigma^2 = G M / (5 r) exactly.
  const potential::PointMass point(1e6);
  const double s = ic::jeans_sigma_r([](double r) { return std::pow(r, -4.0); }, point, 0.3);
  CHECK(s == Approx(std::sqrt(units::G * 1e6 / (5 * 0.3))).epsilon(1e-10));
  // Truncated at r_max: sigma^2 = (G M / 5r)(1 - (r/r_max)^5).
  const double st = ic::jeans_sigma_r([](double r) { return std::pow(r, -4.0); }, point, 0.3, 0.6);
  CHECK(st == Approx(std::sqrt(units::G * 1e6 / (5 * 0.3) * (1 - 1.0 / 32))).epsilon(1e-10));
  CHECK_THROWS_AS(ic::jeans_sigma_r(plummer, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(ic::jeans_sigma_r(plummer, 1.0, 0.5), std::invalid_argument);
  CHECK_THROWS_AS(ic::jeans_sigma_r([](double) { return 0.0; }, plummer, 1.0), std::invalid_argument);
  // rho ~ 1/r in a constant force: int_r^inf rho dPhi/dr dr diverges.
  CHECK_THROWS_AS(ic::jeans_sigma_r([](double r) { return 1 / r; }, [](double) { return 1.0; }, 1.0),
                  std::runtime_error);
}

TEST_CASE("Subhalo presets: the four models and the unknown-name error", "[ic][table1]") {
  REQUIRE(config::subhalo_presets().size() == 4);
  const auto& scu = config::subhalo_preset("SCu");
  CHECK(scu.M0 == 1e8);
  CHECK(scu.r0 == 0.75);
  CHECK(scu.gamma == 1);
  CHECK(scu.particle_mass == 750);
  CHECK(scu.softening == 0.02);
  CHECK(config::subhalo_preset("SCo").gamma == 0);
  CHECK(config::subhalo_preset("LCu").M0 == 1e9);
  CHECK(config::subhalo_preset("LCo").r0 == 1.60);
  CHECK(config::subhalo_preset("LCo").gamma == 0);
  try {
    config::subhalo_preset("lcu");  // names are case-sensitive
    FAIL("no exception for an unknown model");
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    CHECK(what.find("lcu") != std::string::npos);
    for (const char* name : {"SCu", "SCo", "LCu", "LCo"}) CHECK(what.find(name) != std::string::npos);
  }
}

TEST_CASE("Table 1: computed v_circ and sigma_r within 4% of the paper", "[ic][table1]") {
  const auto& rows = config::table1_rows();
  REQUIRE(rows.size() == 8);
  std::size_t launches = 0;
  for (const auto& row : rows) {
    const config::SubhaloPreset& preset = config::subhalo_preset(row.model);
    const potential::Dehnen halo(preset.M0, preset.r0, preset.gamma);  // isolated, untruncated
    const double v_circ = std::sqrt(units::G * halo.enclosed_mass(row.r_p) / row.r_p);
    const double sigma_r = ic::jeans_sigma_r(halo, row.r_p);
    std::printf("%s r_p = %.1f: v_circ %.3f (paper %.1f, %+.1f%%), sigma_r %.3f (paper %.1f, %+.1f%%)\n",
                row.model.c_str(), row.r_p, v_circ, row.v_circ, 100 * (row.v_circ / v_circ - 1), sigma_r,
                row.sigma_r, 100 * (row.sigma_r / sigma_r - 1));
    CHECK(std::fabs(row.v_circ / v_circ - 1) < 0.04);
    CHECK(std::fabs(row.sigma_r / sigma_r - 1) < 0.04);
    // The offset is one factor for all 16 numbers, 1 kpc/Gyr in km/s (a unit slip, G M0
    // effectively 4.4% low): with it every printed value is the closed form to rounding.
    CHECK(std::fabs(row.v_circ - units::time_unit_gyr * v_circ) <= 0.05 + 1e-9);
    CHECK(std::fabs(row.sigma_r - units::time_unit_gyr * sigma_r) <= 0.05 + 1e-9);
    // The printed L0/Lcirc is v_t over the printed v_circ, to the table's rounding
    // (two entries, LCu r_p = 1.0 v_t = -41.1 and LCu r_p = 0.5 v_t = 48.9, are off by 0.1).
    for (const auto& l : row.launches) CHECK(std::fabs(l.v_t / row.v_circ - l.L0_over_Lcirc) < 0.1 + 1e-9);
    launches += row.launches.size();
  }
  CHECK(launches == 55);
}
