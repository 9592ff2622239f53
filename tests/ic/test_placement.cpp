// Placing a subhalo on its host orbit and the GC inside the subhalo.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "ic/placement.h"
#include "orbit/orbit_setup.h"
#include "potential/analytic.h"
#include "potential/galpot.h"

using namespace gcstream;

TEST_CASE("the subhalo starts at 60 kpc on a circular orbit, or at apocentre with the requested eccentricity",
          "[ic][placement]") {
  const potential::GalPot mw(potential::db98_model1());
  for (std::uint64_t seed : {1, 2, 3}) {
    const auto s = ic::host_orbit_start(mw, {60, 0, seed});
    CHECK(norm(s.x) == Approx(60).epsilon(1e-12));
    CHECK(std::fabs(dot(s.x, s.v)) < 1e-9 * norm(s.x) * norm(s.v));  // tangential
    // Circular speed from the radial force at that point (for the flattened host,
    // away from the plane this is the speed of the locally circular orbit).
    const double v_c = std::sqrt(-dot(mw.acceleration(s.x), s.x));
    CHECK(norm(s.v) == Approx(v_c).epsilon(1e-10));
  }
  // In-plane eccentric orbit check by integration (the host is axisymmetric; the plane
  // z = 0 keeps the orbit planar, so apsides are well defined).
  const potential::Dehnen halo(1e12, 20, 1);
  for (double e : {0.1, 0.5, 0.9}) {
    const auto s = ic::host_orbit_start(halo, {60, e, 7});
    const auto aps = orbit::find_apsides(halo, s, 20.0);
    const double e_got = (aps.r_apo - aps.r_peri) / (aps.r_apo + aps.r_peri);
    std::printf("host orbit e=%.1f: r_apo %.4f, r_peri %.4f kpc, measured e %.6f\n", e, aps.r_apo, aps.r_peri, e_got);
    CHECK(aps.r_apo == Approx(60).epsilon(1e-6));
    CHECK(e_got == Approx(e).margin(1e-6));
  }
  CHECK_THROWS_WITH(ic::host_orbit_start(halo, {60, 1.2, 1}), Catch::Contains("eccentricity must be in [0, 1)"));
}

TEST_CASE("the GC sits at r_p with v_t in the subhalo's orbital plane, prograde for v_t > 0", "[ic][placement]") {
  const potential::Dehnen sub(1e8, 0.75, 1);
  const Vec3 L_host = cross(Vec3{60, 0, 0}, Vec3{0, 100, 50});
  for (double v_t : {19.6, -19.6}) {
    const auto g = ic::cluster_start_in_subhalo(sub, 0.5, v_t, L_host, 100, 3);
    CHECK(norm(g.x) == Approx(0.5).epsilon(1e-12));
    CHECK(norm(g.v) == Approx(std::fabs(v_t)).epsilon(1e-12));
    CHECK(std::fabs(dot(g.x, L_host)) < 1e-12 * norm(L_host));  // in the plane
    CHECK(std::fabs(dot(g.v, L_host)) < 1e-12 * norm(L_host) * 20);
    const Vec3 L = cross(g.x, g.v);
    CHECK((dot(L, L_host) > 0) == (v_t > 0));
    CHECK(norm(L) == Approx(0.5 * std::fabs(v_t)).epsilon(1e-12));
  }
  CHECK_THROWS_WITH(ic::cluster_start_in_subhalo(sub, 5.0, 10, L_host, 3.0, 1), Catch::Contains("r_p must be in"));
  CHECK_THROWS_WITH(ic::cluster_start_in_subhalo(sub, 0.5, 100, L_host, 100, 1), Catch::Contains("escape speed"));
}

TEST_CASE("a GC launched along a direction sits on its in-plane part, the seed then has no say", "[ic][placement]") {
  const potential::Dehnen sub(1e8, 0.75, 0);
  const Vec3 x_sub{60, 0, 0}, v_sub{0, 100, 50};
  const Vec3 L_host = cross(x_sub, v_sub);
  for (double v_t : {4.9, -4.9}) {
    const auto out = ic::cluster_start_in_subhalo(sub, 1.0, v_t, L_host, 100, 3, x_sub);
    CHECK(dot(out.x, x_sub) / (norm(out.x) * norm(x_sub)) == Approx(1).epsilon(1e-12));  // outward of the subhalo
    CHECK(norm(out.x) == Approx(1.0).epsilon(1e-12));
    CHECK((dot(cross(out.x, out.v), L_host) > 0) == (v_t > 0));
    const auto other_seed = ic::cluster_start_in_subhalo(sub, 1.0, v_t, L_host, 100, 99, x_sub);
    CHECK(norm(other_seed.x - out.x) == 0);
    const auto in = ic::cluster_start_in_subhalo(sub, 1.0, v_t, L_host, 100, 3, -1.0 * x_sub);
    CHECK(norm(in.x + out.x) < 1e-12);
  }
  // Only the in-plane part counts; a direction along the normal has none.
  const auto tilted = ic::cluster_start_in_subhalo(sub, 1.0, 4.9, L_host, 100, 3, x_sub + 0.3 * L_host);
  CHECK(std::fabs(dot(tilted.x, L_host)) < 1e-12 * norm(L_host));
  CHECK_THROWS_WITH(ic::cluster_start_in_subhalo(sub, 1.0, 4.9, L_host, 100, 3, L_host), Catch::Contains("normal"));
}

TEST_CASE("shift_to removes the centre-of-mass motion before moving a system", "[ic][placement]") {
  Particles p;
  p.push_back({1, 0, 0}, {3, 0, 0}, 1, 0);
  p.push_back({-1, 0, 0}, {1, 0, 0}, 3, 0);
  ic::shift_to(p, {{60, 0, 0}, {0, 190, 0}});
  const Vec3 mv = p.mass[0] * p.vel[0] + p.mass[1] * p.vel[1];
  CHECK(mv.x == Approx(0).margin(1e-12));
  CHECK(mv.y == Approx(4 * 190.0));
  CHECK(p.pos[0].x == 61);
}
