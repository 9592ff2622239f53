#include <catch2/catch.hpp>

#include <cstdio>

#include "analysis/stream_analysis.h"
#include "synthetic_stream.h"

using namespace gcstream;
using namespace gcstream::analysis;

// The size of an SCu/LCu snapshot: 1.33e6 DM particles and 1e4 GC stars, with a
// surviving subhalo (the costliest case for the unbinding) and a GC remnant. How long it
// takes is a figure of `gcstream bench analyze`, not a test.
TEST_CASE("a 1.34e6-particle snapshot with a surviving subhalo is analysed, stars and all species", "[analysis][large]") {
  test::ArcSpec stars;
  stars.n = 8000, stars.sigma_v = 2, stars.transverse_kpc = 0.3;
  auto snap = test::make_arc_stream(stars);
  const Vec3 x = stars.radius * (std::cos(1.5) * stars.e1 + std::sin(1.5) * stars.e2);
  const Vec3 v = stars.speed * (-std::sin(1.5) * stars.e1 + std::cos(1.5) * stars.e2);
  test::add_plummer(snap, x, v, 1e4, 0.01, 2000, io::Component::cluster, 2);
  test::ArcSpec dm = stars;
  dm.n = 1030000, dm.transverse_kpc = 2.0, dm.sigma_v = 10, dm.seed = 3;
  auto dm_snap = test::make_arc_stream(dm);
  for (std::size_t i = 0; i < dm_snap.particles.size(); ++i)
    test::add_particle(snap, dm_snap.particles.pos[i], dm_snap.particles.vel[i], 750, io::Component::dark_matter);
  test::add_plummer(snap, x, v, 2.25e8, 0.75, 300000, io::Component::dark_matter, 4);
  REQUIRE(snap.particles.size() == 1340000);
  const std::string path = "/tmp/gcstream-test-analysis-bench.hdf5";
  io::write_snapshot(path, snap);

  auto o = test::default_analysis();
  o.statistics.segment_deg = {5, 10, 20};
  const auto read = io::read_snapshot(path);
  std::remove(path.c_str());
  REQUIRE(read.particles.size() == 1340000);
  const auto a = analyze_snapshot(read, o, cpu_linalg());
  o.species = Species::all;
  const auto b = analyze_snapshot(read, o, cpu_linalg());
  CHECK(a.enough_stream_stars);
  REQUIRE(a.remnants.subhalo.has_value());
  REQUIRE(a.remnants.gc.has_value());
  // The Plummer spheres (2000 stars, 3e5 DM particles) are the remnants, nearly whole.
  CHECK(a.remnants.gc->bound_count > 1900);
  CHECK(a.remnants.subhalo->bound_count > 250000);
  CHECK(a.statistics.size() == 3);
  CHECK(b.enough_stream_stars);
  CHECK(b.n_species > a.n_species);
}
