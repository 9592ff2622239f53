#include <catch2/catch.hpp>

#include <cstdio>

#include "analysis/stream_analysis.h"
#include "synthetic_stream.h"

using namespace gcstream;
using namespace gcstream::analysis;

TEST_CASE("w recovers the transverse spread s within 3% at 20-100 kpc for s = 20 pc - 2 kpc", "[analysis]") {
  const auto o = test::default_analysis();
  for (double radius : {20.0, 60.0, 100.0})
    for (double s : {0.02, 0.2, 2.0}) {
      test::ArcSpec arc;
      arc.radius = radius;
      arc.transverse_kpc = s;
      arc.sigma_v = 1.0;
      arc.seed = static_cast<unsigned>(radius * 10 + s * 1000);
      const auto a = analyze_snapshot(test::make_arc_stream(arc), o, cpu_linalg());
      INFO("R = " << radius << " kpc, s = " << s * 1000 << " pc: w = " << a.statistics[0].w_pc.value << " +- "
                  << a.statistics[0].w_pc.err << " pc over " << a.statistics[0].segments.size() << " segments");
      REQUIRE(a.enough_stream_stars);
      std::printf("w recovery: R = %5.0f kpc, s = %6.0f pc -> w = %8.2f pc (%+.2f%%)\n", radius, s * 1000,
                  a.statistics[0].w_pc.value, 100 * (a.statistics[0].w_pc.value / (s * 1000) - 1));
      CHECK_FALSE(a.remnants.gc.has_value());
      CHECK(a.statistics[0].w_pc.value == Approx(s * 1000).epsilon(0.03));
    }
}

TEST_CASE("sigma_vlos and sigma_Lz recover known spreads within 5% despite along-stream gradients", "[analysis]") {
  const auto o = test::default_analysis();
  for (double sigma_v : {1.0, 5.0}) {
    test::ArcSpec arc;  // in the z = 0 plane, so R_cyl = R and the L_z spread is known exactly
    arc.e1 = {1, 0, 0};
    arc.e2 = {0, 1, 0};
    arc.theta0 = 0.6, arc.theta1 = 1.8;
    arc.transverse_kpc = 0.05;
    arc.sigma_v = sigma_v;
    arc.speed_gradient = 0.3;  // 60 km/s per radian: several km/s across one segment
    arc.seed = static_cast<unsigned>(11 * sigma_v);
    const auto a = analyze_snapshot(test::make_arc_stream(arc), o, cpu_linalg());
    REQUIRE(a.enough_stream_stars);
    const auto& st = a.statistics[0];
    // L_z = x v_y - y v_x: the velocity noise gives R sigma_v, the radial offsets s v.
    const double expected_lz = std::hypot(arc.radius * sigma_v, arc.transverse_kpc * arc.speed);
    INFO("sigma_v = " << sigma_v << ": sigma_vlos = " << st.sigma_vlos.value << ", sigma_Lz = " << st.sigma_lz.value
                      << " (expected " << expected_lz << ")");
    std::printf("velocity recovery: sigma_v = %.1f -> sigma_vlos = %.3f (%+.2f%%), sigma_Lz = %.2f vs %.2f (%+.2f%%)\n",
                sigma_v, st.sigma_vlos.value, 100 * (st.sigma_vlos.value / sigma_v - 1), st.sigma_lz.value, expected_lz,
                100 * (st.sigma_lz.value / expected_lz - 1));
    CHECK(st.sigma_vlos.value == Approx(sigma_v).epsilon(0.05));
    CHECK(st.sigma_lz.value == Approx(expected_lz).epsilon(0.05));
    // Without the detrending the gradients would dominate: check they are really there.
    double lo = 1e9, hi = -1e9;
    for (const auto& seg : st.segments) lo = std::min(lo, seg.distance_kpc), hi = std::max(hi, seg.distance_kpc);
    CHECK(hi - lo > 5);
  }
}

TEST_CASE("several segment lengths at once, or a fixed number of stars per segment", "[analysis]") {
  auto o = test::default_analysis();
  o.statistics.segment_deg = {5, 10, 20};
  test::ArcSpec arc;
  arc.sigma_v = 1;
  const auto snap = test::make_arc_stream(arc);
  const auto a = analyze_snapshot(snap, o, cpu_linalg());
  REQUIRE(a.statistics.size() == 3);
  for (const auto& st : a.statistics) CHECK(st.w_pc.value == Approx(100).epsilon(0.03));
  CHECK(a.statistics[0].segments.size() > a.statistics[2].segments.size());
  o.statistics.stars_per_segment = 1000;
  const auto b = analyze_snapshot(snap, o, cpu_linalg());
  REQUIRE(b.statistics.size() == 1);
  CHECK(b.statistics[0].segmentation == "1000 stars");
  CHECK(b.statistics[0].segments.size() == 20);
  CHECK(b.statistics[0].w_pc.value == Approx(100).epsilon(0.03));
}

TEST_CASE("a curved stream (degree-3 track) is followed", "[analysis]") {
  // Built in a known sky frame: phi2 = cubic(phi1) with 0.1 deg scatter at 30 kpc.
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> along(-40, 40);
  const Observer sun = schoenrich2010_observer(222.06);
  const StreamFrame f = make_stream_frame({0.2, 0.3, 0.93}, {0.6, 0.8, 0});
  const Vec3 x = f.origin(), y = cross(f.pole(), x);
  auto cubic = [](double p) { return 1.0 + 0.08 * p + 2e-3 * p * p - 6e-5 * p * p * p; };  // up to ~6 deg off
  std::vector<double> phi1, phi2;
  io::Snapshot s;
  for (int i = 0; i < 20000; ++i) {
    const double p1 = along(rng), p2 = cubic(p1) + 0.1 * g(rng);
    phi1.push_back(p1), phi2.push_back(p2);
    const double a = p1 / deg_per_rad, b = p2 / deg_per_rad;
    const Vec3 n = std::cos(b) * (std::cos(a) * x + std::sin(a) * y) + std::sin(b) * f.pole();
    test::add_particle(s, sun.position + 30.0 * n, sun.velocity + Vec3{0, 0, 0} + 50.0 * cross(f.pole(), n) + Vec3{g(rng), g(rng), g(rng)}, 5,
                       io::Component::cluster);
  }
  const Track t = fit_track(phi1, phi2, cpu_linalg());
  CHECK(t.scatter_deg == Approx(0.1).epsilon(0.03));
  for (double p : {-35.0, -10.0, 0.0, 20.0, 38.0}) CHECK(t(p) == Approx(cubic(p)).margin(0.01));
  // Through the whole chain (its own fitted frame): the width is 0.1 deg at 30 kpc = 52 pc.
  const auto a = analyze_snapshot(s, test::default_analysis(), cpu_linalg());
  REQUIRE(a.enough_stream_stars);
  CHECK(a.track.scatter_deg == Approx(0.1).epsilon(0.05));
  CHECK(a.statistics[0].w_pc.value == Approx(0.1 / deg_per_rad * 30000).epsilon(0.03));
}

TEST_CASE("the track ignores a broad cocoon and profiles show both components", "[analysis]") {
  test::ArcSpec narrow;
  narrow.transverse_kpc = 0.05, narrow.sigma_v = 1, narrow.n = 15000;
  test::ArcSpec cocoon = narrow;
  cocoon.transverse_kpc = 1.0, cocoon.n = 5000, cocoon.seed = 9;
  const auto snap = test::make_arc_stream(cocoon, test::make_arc_stream(narrow));
  const auto a = analyze_snapshot(snap, test::default_analysis(), cpu_linalg());
  const double d = a.statistics[0].segments[0].distance_kpc;
  CHECK(a.track.scatter_deg < 2.0 * 0.05 / d * deg_per_rad);  // the narrow component sets the clipping scale
  const auto& h = a.profile_stars;
  const std::size_t centre = h.counts.size() / 2;
  CHECK(h.counts[centre] > 20 * h.counts[centre + 20]);  // narrow peak over the cocoon at 2 deg
  CHECK(h.counts[centre + 20] > 0);
  CHECK(a.counts.total > 0.7 * snap.particles.size());
  for (std::size_t k = 0; k < a.counts.counts.size(); ++k) CHECK(a.counts.errors[k] == Approx(std::sqrt(a.counts.counts[k])));
}
