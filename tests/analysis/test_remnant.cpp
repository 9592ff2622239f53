#include <catch2/catch.hpp>
#include <numeric>
#include <random>

#include "analysis/remnant.h"
#include "analysis/stream_analysis.h"
#include "synthetic_stream.h"

using namespace gcstream;
using namespace gcstream::analysis;

namespace {

// The arc's position and velocity at angle t (see ArcSpec).
void arc_point(const test::ArcSpec& a, double t, Vec3& x, Vec3& v) {
  x = a.radius * (std::cos(t) * a.e1 + std::sin(t) * a.e2);
  v = a.speed * (-std::sin(t) * a.e1 + std::cos(t) * a.e2);
}

}  // namespace

TEST_CASE("a bound clump placed in the stream is found and masked", "[analysis]") {
  test::ArcSpec arc;
  arc.transverse_kpc = 0.1, arc.sigma_v = 1;
  auto snap = test::make_arc_stream(arc);
  Vec3 x, v;
  arc_point(arc, 1.5, x, v);
  const std::size_t first = snap.particles.size();
  test::add_plummer(snap, x, v, 2e4, 0.005, 4000, io::Component::cluster, 21);  // a 2e4 Msun GC remnant
  const auto r = find_remnants(snap);
  REQUIRE(r.gc.has_value());
  CHECK(norm(r.gc->centre - x) < 0.003);
  CHECK(norm(r.gc->velocity - v) < 0.5);
  CHECK(r.gc->bound_count > 3800);
  CHECK(r.gc->bound_mass == Approx(2e4).epsilon(0.05));
  std::size_t masked_clump = 0, masked_stream = 0;
  for (std::size_t i = 0; i < snap.particles.size(); ++i) (i >= first ? masked_clump : masked_stream) += r.masked[i];
  CHECK(masked_clump > 3990);
  CHECK(masked_stream < 160);  // only the stream stars within the 0.2 kpc mask (~110 expected)
  // With the clump masked the stream statistics are those of the stream alone, and
  // phi1 = 0 sits at the remnant.
  const auto a = analyze_snapshot(snap, test::default_analysis(), cpu_linalg());
  REQUIRE(a.enough_stream_stars);
  CHECK(a.statistics[0].w_pc.value == Approx(100).epsilon(0.03));
  CHECK(a.gc_stream_coords.x == Approx(0).margin(1e-9));
  CHECK(std::fabs(a.gc_stream_coords.y - a.track(0)) < 0.02);  // the track runs through it
}

TEST_CASE("a micro-galaxy (stars bound to a surviving subhalo) is found apart from the GC", "[analysis]") {
  test::ArcSpec arc;
  arc.transverse_kpc = 0.1, arc.sigma_v = 1;
  Vec3 gc_x, gc_v, sub_x, sub_v;
  arc_point(arc, 1.4, gc_x, gc_v);
  arc_point(arc, 1.9, sub_x, sub_v);
  // The stream stars that co-move through the subhalo's Jacobi sphere (~1.3 kpc) would
  // be bound to it too; keep them out so the micro-galaxy's membership is known.
  io::Snapshot snap;
  const auto stream = test::make_arc_stream(arc);
  for (std::size_t i = 0; i < stream.particles.size(); ++i)
    if (norm(stream.particles.pos[i] - sub_x) > 2.0)
      test::add_particle(snap, stream.particles.pos[i], stream.particles.vel[i], 5, io::Component::cluster);
  test::add_plummer(snap, gc_x, gc_v, 2e4, 0.005, 4000, io::Component::cluster, 31);
  test::add_plummer(snap, sub_x, sub_v, 1e7, 0.3, 4000, io::Component::dark_matter, 32);
  test::add_plummer(snap, sub_x, sub_v, 1500, 0.3, 300, io::Component::cluster, 33, 1e7);  // tracers
  const auto r = find_remnants(snap);
  REQUIRE(r.gc.has_value());
  REQUIRE(r.subhalo.has_value());
  REQUIRE(r.micro_galaxy.has_value());
  CHECK(norm(r.gc->centre - gc_x) < 0.003);
  CHECK(norm(r.subhalo->centre - sub_x) < 0.08);
  CHECK(r.subhalo->bound_mass == Approx(0.92e7).epsilon(0.05));
  CHECK(r.subhalo->jacobi_radius == Approx(1.3).epsilon(0.1));
  CHECK(r.micro_galaxy->bound_count > 250);  // ~92% of the tracers lie within r_J
  CHECK(r.micro_galaxy->bound_count <= 300);
  // ~22 tracers of the Plummer tails lie beyond r_J, unmasked, up to 6 kpc off the
  // stream: the paper's plain dispersion counts them (as debris of the micro-galaxy),
  // the clipped estimator leaves them out and sees the stream alone.
  auto o = test::default_analysis();
  o.statistics.clip_sigma = 4;
  const auto a = analyze_snapshot(snap, o, cpu_linalg());
  REQUIRE(a.enough_stream_stars);
  CHECK(a.statistics[0].w_pc.value == Approx(100).epsilon(0.03));
  CHECK(a.micro_galaxy_stream_coords.x > 10);  // ahead of the GC along phi1
  const auto plain = analyze_snapshot(snap, test::default_analysis(), cpu_linalg());
  CHECK(plain.statistics[0].w_pc.value > a.statistics[0].w_pc.value);
}

TEST_CASE("a cluster that has not made a stream reports too few stream stars instead of a width", "[analysis]") {
  test::ArcSpec arc;  // 50 escaped stars ...
  arc.n = 50, arc.theta0 = 1.49, arc.theta1 = 1.51, arc.sigma_v = 0.5;
  auto snap = test::make_arc_stream(arc);
  Vec3 x, v;
  arc_point(arc, 1.5, x, v);
  test::add_plummer(snap, x, v, 5e4, 0.01, 9950, io::Component::cluster, 41);  // ... and 99.5% in the cluster
  const auto a = analyze_snapshot(snap, test::default_analysis(), cpu_linalg());
  CHECK_FALSE(a.enough_stream_stars);
  CHECK(a.statistics.empty());
  CHECK_THAT(a.message, Catch::Contains("too few stream stars"));
  REQUIRE(a.remnants.gc.has_value());
  CHECK(a.remnants.gc->bound_count > 9800);
}

TEST_CASE("the self-bound mass of a subhalo remnant is found amid debris all round its orbit", "[analysis]") {
  // A 1e7 Msun remnant on a 60 kpc circular orbit and 4e7 Msun of debris spread evenly
  // round the orbit, whose mean velocity is ~0: the core velocity must come from the
  // remnant's own innermost particles.
  io::Snapshot snap;
  const Vec3 x{60, 0, 0}, v{0, 190, 0};
  test::add_plummer(snap, x, v, 1e7, 0.3, 4000, io::Component::dark_matter, 51);
  std::mt19937_64 rng(52);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int k = 0; k < 16000; ++k) {
    const double t = 0.3 + (2 * M_PI - 0.6) * (k + 0.5) / 16000;  // all round, not on the remnant
    const Vec3 dx{0.5 * g(rng), 0.5 * g(rng), 0.5 * g(rng)}, dv{5 * g(rng), 5 * g(rng), 5 * g(rng)};
    snap.particles.push_back(Vec3{60 * std::cos(t), 60 * std::sin(t), 0} + dx,
                             Vec3{-190 * std::sin(t), 190 * std::cos(t), 0} + dv, 2500, 0.02);
    snap.components.push_back(io::Component::dark_matter);
  }
  std::vector<std::size_t> all(snap.particles.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  Vec3 velocity;
  const auto members = bound_set(snap.particles, all, x, velocity, 0.05);
  double m = 0;
  std::size_t from_remnant = 0;
  for (std::size_t i : members) m += snap.particles.mass[i], from_remnant += i < 4000;
  CHECK(m == Approx(1e7).epsilon(0.05));
  CHECK(from_remnant > 3800);
  CHECK(norm(velocity - v) < 1.0);
}
