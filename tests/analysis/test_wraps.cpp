#include <catch2/catch.hpp>

#include <cstdio>
#include <random>

#include "analysis/stream_analysis.h"
#include "synthetic_stream.h"

using namespace gcstream;
using namespace gcstream::analysis;

namespace {

// Streams drawn directly in a known sky frame: a star at (phi1, phi2) deg and
// heliocentric distance d, moving at `speed` along phi1 (plus a little noise).
struct SkyBuilder {
  Observer sun = schoenrich2010_observer(222.06);
  StreamFrame f = make_stream_frame({0.2, 0.3, 0.93}, {0.6, 0.8, 0});
  io::Snapshot snap;
  std::mt19937_64 rng{17};
  std::normal_distribution<double> g{0, 1};

  Vec3 direction(double phi1, double phi2) const {
    const Vec3 x = f.origin(), y = cross(f.pole(), x);
    const double a = phi1 / deg_per_rad, b = phi2 / deg_per_rad;
    return std::cos(b) * (std::cos(a) * x + std::sin(a) * y) + std::sin(b) * f.pole();
  }
  // Velocity along the sky direction of increasing phi1 rotated by `angle_deg` towards +phi2.
  void add(double phi1, double phi2, double d, double speed, double angle_deg = 0) {
    const Vec3 n = direction(phi1, phi2);
    const Vec3 e1 = cross(f.pole(), n), e2 = cross(n, e1);
    const double c = std::cos(angle_deg / deg_per_rad), s = std::sin(angle_deg / deg_per_rad);
    test::add_particle(snap, sun.position + d * n,
                       sun.velocity + speed * (c * (1 / norm(e1)) * e1 + s * (1 / norm(e2)) * e2) +
                           Vec3{g(rng), g(rng), g(rng)},
                       5, io::Component::cluster);
  }
};

// The main stream: phi1 in [-40, 40], 0.1 deg wide, 50 pc deep, at distance(phi1).
template <class Distance>
void add_main_stream(SkyBuilder& b, std::size_t n, Distance distance) {
  std::uniform_real_distribution<double> along(-40, 40);
  for (std::size_t i = 0; i < n; ++i) {
    const double p1 = along(b.rng);
    b.add(p1, 0.1 * b.g(b.rng), distance(p1) + 0.05 * b.g(b.rng), 50);
  }
}

}  // namespace

TEST_CASE("a second wrap crossing the stream at another distance is left out of the statistics", "[analysis][wraps]") {
  SkyBuilder b;
  add_main_stream(b, 20000, [](double) { return 30.0; });
  // Another wrap, 8 kpc nearer, crossing the main one at 25 degrees about phi1 = 3.
  const double tilt = std::tan(25 / deg_per_rad);
  std::uniform_real_distribution<double> across(-8, 14);
  const std::size_t n_wrap = 3000;
  for (std::size_t i = 0; i < n_wrap; ++i) {
    const double p1 = across(b.rng);
    b.add(p1, tilt * (p1 - 3) + 0.1 * b.g(b.rng), 22.0 + 0.05 * b.g(b.rng), 80, 25);
  }
  auto o = test::default_analysis();
  const auto a = analyze_snapshot(b.snap, o, cpu_linalg());
  REQUIRE(a.enough_stream_stars);
  const double expected = 0.1 / deg_per_rad * 30000;  // 52.4 pc
  std::printf("second wrap: %zu of %zu crossing stars left out, window %.2f kpc; w = %.1f pc (expected %.1f)\n",
              a.wraps.n_other, n_wrap, a.wraps.window_kpc, a.statistics[0].w_pc.value, expected);
  CHECK(a.wraps.applied);
  CHECK(a.wraps.n_other >= n_wrap - 5);
  CHECK(a.wraps.n_other <= n_wrap + 5);  // hardly a main-wrap star
  CHECK(a.statistics[0].w_pc.value == Approx(expected).epsilon(0.03));
  CHECK(a.statistics[0].stacked.n_components == 1);
  // Without the cut the crossing wrap dominates the segments it crosses.
  o.wraps.window_sigma = 0;
  const auto all = analyze_snapshot(b.snap, o, cpu_linalg());
  std::printf("second wrap kept: w = %.1f pc\n", all.statistics[0].w_pc.value);
  CHECK_FALSE(all.wraps.applied);
  CHECK(all.wraps.n_other == 0);
  CHECK(all.statistics[0].w_pc.value > 2 * expected);
}

TEST_CASE("the depth window grows from the narrow core to take in a wide cocoon, not another wrap", "[analysis][wraps]") {
  // Depth offsets about a distance gradient: a 100 pc core (90%), a 1 kpc cocoon (10%)
  // and another wrap 12 kpc behind; the floor of the window (1 kpc) is far too small
  // for the cocoon, so only the iteration can keep it.
  std::mt19937_64 rng(23);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> along(-30, 30);
  std::vector<double> phi1, d;
  const std::size_t n_core = 27000, n_cocoon = 3000, n_wrap = 2000;
  for (std::size_t i = 0; i < n_core + n_cocoon + n_wrap; ++i) {
    const double p = along(rng);
    const double offset = i < n_core ? 0.1 * g(rng) : i < n_core + n_cocoon ? 1.0 * g(rng) : 12 + 0.1 * g(rng);
    phi1.push_back(p), d.push_back(40 + 0.2 * p + offset);
  }
  const auto w = select_main_wrap(phi1, d, cpu_linalg());
  std::size_t cocoon_lost = 0, wrap_kept = 0;
  for (std::size_t i = n_core; i < n_core + n_cocoon; ++i) cocoon_lost += !w.main[i];
  for (std::size_t i = n_core + n_cocoon; i < w.main.size(); ++i) wrap_kept += w.main[i];
  std::printf("depth window: sigma_depth %.3f kpc, window %.2f kpc; cocoon stars lost %zu of %zu, wrap stars kept %zu\n",
              w.depth_sigma_kpc, w.window_kpc, cocoon_lost, n_cocoon, wrap_kept);
  CHECK(w.depth_sigma_kpc == Approx(std::sqrt(0.9 * 0.01 + 0.1 * 1.0)).epsilon(0.05));
  CHECK(cocoon_lost <= 9);  // 10 sigma_depth = 3.3 cocoon sigmas: 0.1% (3 stars) expected
  CHECK(wrap_kept == 0);
  CHECK(w.n_other == n_wrap + cocoon_lost);
  WrapOptions none;
  none.window_sigma = 0;
  CHECK(select_main_wrap(phi1, d, cpu_linalg(), none).n_other == 0);
}

TEST_CASE("path length along the stream follows the distance track and the sphere's metric", "[analysis][wraps]") {
  Track flat;  // phi2 = 0
  flat.coefficients = {0.0};
  flat.phi1_min = -40, flat.phi1_max = 40;
  Track distance;  // D = 30 + 0.1 phi1 kpc
  distance.coefficients = {30.0, 0.1};
  distance.phi1_min = -40, distance.phi1_max = 40;
  // ds = sqrt(D^2 + (dD/dphi1[rad])^2) dphi1[rad]; with u = D and a = 0.1 deg_per_rad,
  // ds = sqrt(u^2 + a^2) du / a, whose integral is closed.
  const double a = 0.1 * deg_per_rad;
  auto primitive = [&](double u) { return 0.5 * (u * std::sqrt(u * u + a * a) + a * a * std::asinh(u / a)) / a; };
  const AlongStream along(flat, distance, -40, 40);
  for (double p : {-40.0, -12.5, 0.0, 7.0, 40.0})
    CHECK(along(p) == Approx(primitive(30 + 0.1 * p) - primitive(30)).margin(1e-6 * 30));
  // On a small circle phi2 = 20 deg at a fixed distance the length is D cos(20 deg) dphi1.
  Track small_circle = flat;
  small_circle.coefficients = {20.0};
  Track fixed = distance;
  fixed.coefficients = {30.0};
  const AlongStream circle(small_circle, fixed, -40, 40);
  CHECK(circle(30) == Approx(30 * std::cos(20 / deg_per_rad) * 30 / deg_per_rad).epsilon(1e-6));
  // Beyond the tracks' range they are held, not extrapolated.
  const AlongStream beyond(flat, fixed, -60, 60);
  CHECK(beyond(60) == Approx(30 * 60 / deg_per_rad).epsilon(1e-6));
}

TEST_CASE("segments of a fixed length in kpc along the stream", "[analysis][wraps]") {
  SkyBuilder b;
  add_main_stream(b, 20000, [](double p1) { return 30.0 + 0.1 * p1; });  // 26-34 kpc
  auto o = test::default_analysis();
  o.statistics.segment_kpc = {2.0, 4.0};
  const auto a = analyze_snapshot(b.snap, o, cpu_linalg());
  REQUIRE(a.statistics.size() == 2);
  CHECK(a.statistics[0].segmentation == "2 kpc");
  CHECK(a.statistics[0].segment_kpc == 2.0);
  CHECK(a.statistics[0].segment_deg == 0);
  // About 42 kpc of stream: ~21 and ~11 segments, each spanning 2 (4) kpc / D of phi1.
  CHECK(a.statistics[0].segments.size() >= 20);
  CHECK(a.statistics[0].segments.size() <= 23);
  CHECK(a.statistics[1].segments.size() >= 10);
  CHECK(a.statistics[1].segments.size() <= 12);
  for (const auto& seg : a.statistics[0].segments) {
    CHECK(seg.along_hi_kpc - seg.along_lo_kpc == Approx(2.0));
    if (seg.n > 400)  // full segments: their phi1 span is 2 kpc at their distance
      CHECK((seg.phi1_hi - seg.phi1_lo) / deg_per_rad * seg.distance_kpc == Approx(2.0).epsilon(0.05));
  }
  // The width is 0.1 deg times the distance, averaged over segments: ~ 52 pc.
  for (const auto& st : a.statistics) CHECK(st.w_pc.value == Approx(0.1 / deg_per_rad * 30000).epsilon(0.03));
  const auto labels = segmentation_labels(o.statistics);
  CHECK(labels == std::vector<std::string>{"2 kpc", "4 kpc"});
  StreamSample no_path;
  no_path.phi1_deg = {1, 2, 3};
  CHECK_THROWS_AS(stream_statistics(no_path, o.statistics), std::invalid_argument);
}
