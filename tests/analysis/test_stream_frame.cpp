#include <catch2/catch.hpp>

#include <random>

#include "analysis/observer.h"
#include "analysis/run_host.h"
#include "analysis/stream_frame.h"

using namespace gcstream;
using namespace gcstream::analysis;

TEST_CASE("observer: distances, directions and v_los relative to the Sun", "[analysis]") {
  const Observer sun = schoenrich2010_observer(220.0);
  CHECK(sun.velocity.y == Approx(232.24));
  const auto view = observe(sun, {{12, 0, 0}, {-8, 10, 0}}, {{0, 0, 0}, {0, 0, 0}});
  CHECK(view.distance[0] == Approx(20));
  CHECK(view.v_los[0] == Approx(-11.1));  // the Sun moves towards +x at 11.1 km/s
  CHECK(view.v_los[1] == Approx(-232.24));
  const Observer astro = observer_by_name("astropy-v4", 220.0);
  CHECK(norm(astro.position) == Approx(8.122));
  CHECK(astro.position.z == Approx(0.0208));
  CHECK_THROWS_WITH(observer_by_name("ptolemy", 220.0), Catch::Contains("unknown observer"));
  CHECK(observer_by_name("schoenrich2010", 220.0).velocity.y == Approx(232.24));
  // A snapshot without parameters is a DB98 run: the Sun on DB98's v_c(8 kpc).
  CHECK(RunHostGalaxy().circular_speed_at_sun(io::Snapshot{}) == Approx(222.06).margin(0.5));
}

TEST_CASE("the great-circle pole is recovered within 0.1 deg", "[analysis]") {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> along(-0.6, 0.9);
  const Vec3 pole = (1 / std::sqrt(1 + 0.3 * 0.3 + 0.7 * 0.7)) * Vec3{0.3, -0.7, 1.0};
  const StreamFrame truth = make_stream_frame(pole, {1, 0, 0});
  const Vec3 x = truth.origin(), y = cross(pole, x);
  std::vector<Vec3> n;
  for (int i = 0; i < 5000; ++i) {
    const double phi1 = along(rng), phi2 = 0.5 / deg_per_rad * g(rng);
    n.push_back(std::cos(phi2) * (std::cos(phi1) * x + std::sin(phi1) * y) + std::sin(phi2) * pole);
  }
  const Vec3 fitted = fit_pole(n, cpu_linalg());
  CHECK(std::acos(std::min(1.0, std::fabs(dot(fitted, pole)))) * deg_per_rad < 0.1);
  // Motion towards +phi1 orients the pole; phi1 = 0 sits at the requested origin.
  std::vector<Vec3> v;
  for (const auto& u : n) v.push_back(100.0 * cross(pole, u));
  const Vec3 oriented = orient_pole(-1.0 * fitted, n, v);
  CHECK(dot(oriented, pole) > 0.99);
  const StreamFrame f = make_stream_frame(oriented, n[0]);
  const auto c = to_stream_coords(f, {n[0]}, cpu_linalg());
  CHECK(c.phi1_deg[0] == Approx(0).margin(1e-9));
  const StreamFrame m = median_stream_frame(oriented, n);
  const auto cm = to_stream_coords(m, n, cpu_linalg());
  std::size_t negative = 0;
  for (double p : cm.phi1_deg) negative += p < 0;
  CHECK(negative == Approx(n.size() / 2).margin(2));
}
