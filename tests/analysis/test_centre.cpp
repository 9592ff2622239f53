#include <catch2/catch.hpp>
#include <random>

#include "analysis/centre.h"

using namespace gcstream;
using namespace gcstream::analysis;

namespace {

// The method written plainly: each shrink measures every member's distance, shrinks the
// radius (on past the farthest member if nobody lies beyond it), then keeps and sums.
Vec3 plain_shrinking_spheres(const Particles& p, double shrink, std::size_t min_particles) {
  std::vector<std::size_t> members(p.size());
  Vec3 c;
  double mass = 0;
  for (std::size_t i = 0; i < p.size(); ++i) members[i] = i, c += p.mass[i] * p.pos[i], mass += p.mass[i];
  c *= 1 / mass;
  double radius = 0;
  for (const auto& x : p.pos) radius = std::max(radius, norm(x - c));
  while (members.size() > min_particles) {
    double farthest = 0;
    for (std::size_t i : members) farthest = std::max(farthest, norm(p.pos[i] - c));
    do radius *= shrink;
    while (farthest < radius && radius > 0);
    std::vector<std::size_t> kept;
    Vec3 s;
    double ms = 0;
    for (std::size_t i : members)
      if (norm(p.pos[i] - c) < radius) kept.push_back(i), s += p.mass[i] * p.pos[i], ms += p.mass[i];
    if (kept.size() < min_particles || ms == 0) break;
    c = (1 / ms) * s;
    members.swap(kept);
  }
  return c;
}

// A Plummer-like clump of `n` at `centre` (scale a) in a uniform box of `background`.
Particles clump_in_box(std::size_t n, std::size_t background, const Vec3& centre, double a, double box,
                       unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Particles p;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = a / std::sqrt(std::pow(u(rng), -2.0 / 3.0) - 1);
    const double ct = 2 * u(rng) - 1, st = std::sqrt(1 - ct * ct), ph = 2 * M_PI * u(rng);
    p.push_back(centre + r * Vec3{st * std::cos(ph), st * std::sin(ph), ct}, {}, 1 + u(rng), 0.01);
  }
  for (std::size_t i = 0; i < background; ++i)
    p.push_back(box * Vec3{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5}, {}, 1 + u(rng), 0.01);
  return p;
}

}  // namespace

TEST_CASE("shrinking spheres find the centre the plain method finds, bit for bit", "[analysis][centre]") {
  const Vec3 centre{3.0, -2.0, 1.0};
  SECTION("a clump in a wide background (the subhalo's case: many shrinks drop few)") {
    const auto p = clump_in_box(20000, 5000, centre, 0.5, 400, 5);
    const Vec3 c = shrinking_sphere_centre(p, 0.9, 200);
    const Vec3 ref = plain_shrinking_spheres(p, 0.9, 200);
    CHECK(c.x == ref.x);
    CHECK(c.y == ref.y);
    CHECK(c.z == ref.z);
    CHECK(norm(c - centre) < 0.05);
  }
  SECTION("a lone clump, no outliers (shrinks that drop nobody)") {
    const auto p = clump_in_box(3000, 0, centre, 0.5, 0, 8);
    for (double shrink : {0.5, 0.9, 0.97}) {
      const Vec3 c = shrinking_sphere_centre(p, shrink, 30);
      const Vec3 ref = plain_shrinking_spheres(p, shrink, 30);
      CHECK(c.x == ref.x);
      CHECK(c.y == ref.y);
      CHECK(c.z == ref.z);
    }
  }
  SECTION("two particles far apart, one heavy: the sphere stops before it empties") {
    Particles p;
    p.push_back({0, 0, 0}, {}, 3.0, 0.01);
    p.push_back({10, 0, 0}, {}, 1.0, 0.01);
    const Vec3 c = shrinking_sphere_centre(p, 0.9, 1);
    const Vec3 ref = plain_shrinking_spheres(p, 0.9, 1);
    CHECK(c.x == ref.x);
    CHECK(c.x == 0.0);  // the far light one is dropped: the heavy one alone is the centre
  }
}

TEST_CASE("shrinking spheres refuse an empty set and a shrink outside (0, 1)", "[analysis][centre]") {
  Particles none;
  CHECK_THROWS_WITH(shrinking_sphere_centre(none), Catch::Contains("no particles"));
  Particles one;
  one.push_back({1, 2, 3}, {}, 1.0, 0.01);
  CHECK_THROWS_WITH(shrinking_sphere_centre(one, 1.0), Catch::Contains("shrink factor"));
}
