// The set-up options of the paper-comparison hypotheses (docs/paper-comparison.md):
// the GC's launch direction in the subhalo and the King DF with or without softening.
#include <catch2/catch.hpp>

#include <cmath>

#include "config/run_config.h"
#include "ic/placement.h"
#include "run/scenario.h"

using namespace gcstream;

namespace {

// A coarse SCo (DM of 1e6 Msun) with a GC of 1000 stars: seconds to sample.
config::RunConfig coarse_sco(const std::vector<std::string>& extra) {
  std::vector<std::string> o = {"Subhalo:model=SCo", "Subhalo:particle_mass=1e6", "Cluster:particle_mass=50",
                                "Cluster:r_p=1.0", "Cluster:v_t=4.9"};
  o.insert(o.end(), extra.begin(), extra.end());
  auto cfg = config::RunConfig::quick_demo();
  cfg.apply_overrides(o);
  return cfg;
}

struct Centres {
  Vec3 gc, gc_v;
  double gc_kinetic = 0;  // per unit mass, in the GC's own frame
};

Centres centres(const io::Snapshot& s) {
  Centres c;
  double mg = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const double m = s.particles.mass[i];
    if (s.components[i] == io::Component::cluster) c.gc += m * s.particles.pos[i], c.gc_v += m * s.particles.vel[i], mg += m;
  }
  c.gc = (1 / mg) * c.gc, c.gc_v = (1 / mg) * c.gc_v;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.components[i] == io::Component::cluster) {
      const Vec3 dv = s.particles.vel[i] - c.gc_v;
      c.gc_kinetic += 0.5 * s.particles.mass[i] * dot(dv, dv) / mg;
    }
  return c;
}

bool same(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].z != b[i].z) return false;
  return true;
}

}  // namespace

TEST_CASE("Cluster:launch_direction outward puts the GC on the line from the Galactic centre through the subhalo",
          "[run][scenario]") {
  for (const char* d : {"outward", "inward"}) {
    const auto cfg = coarse_sco({std::string("Cluster:launch_direction=") + d});
    const auto sc = run::build_scenario(cfg);
    // The subhalo's centre: its host-orbit start (the coarse DM's own centre of mass is noisy).
    const Vec3 x_sub = ic::host_orbit_start(*sc.host, {60, 0, 1}).x;
    const Vec3 rel = centres(sc.initial).gc - x_sub;
    const double cosine = dot(rel, x_sub) / (norm(rel) * norm(x_sub));
    INFO(d << ": cos = " << cosine << ", |rel| = " << norm(rel));
    CHECK(cosine * (std::string(d) == "outward" ? 1 : -1) > 0.9999);
    CHECK(norm(rel) == Approx(1.0).epsilon(1e-3));
  }
  // The default stays the random in-plane direction of every earlier run.
  const auto a = run::build_scenario(coarse_sco({})).initial, b = run::build_scenario(coarse_sco({"Cluster:launch_direction=random"})).initial;
  CHECK(same(a.particles.pos, b.particles.pos));
}

TEST_CASE("Cluster:softened_df false samples the plain King DF, hotter under softening", "[run][scenario]") {
  // 10 pc softening in a King core of ~26 pc: the plain DF is far from equilibrium.
  const auto soft = centres(run::build_scenario(coarse_sco({"Cluster:softening=0.01"})).initial);
  const auto plain = centres(run::build_scenario(coarse_sco({"Cluster:softening=0.01", "Cluster:softened_df=false"})).initial);
  INFO("kinetic energy per unit mass: softened DF " << soft.gc_kinetic << ", plain " << plain.gc_kinetic);
  CHECK(plain.gc_kinetic > 1.05 * soft.gc_kinetic);
  // The subhalo's DF has the same switch.
  const auto dm_soft = run::build_scenario(coarse_sco({})).initial;
  const auto dm_plain = run::build_scenario(coarse_sco({"Subhalo:softened_df=false"})).initial;
  CHECK(!same(dm_soft.particles.vel, dm_plain.particles.vel));
  CHECK_THROWS_WITH(coarse_sco({"Cluster:launch_direction=sideways"}), Catch::Contains("launch_direction"));
}
