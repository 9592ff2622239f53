#include "run/scenario.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "ic/dehnen_sphere.h"
#include "ic/king.h"
#include "ic/placement.h"
#include "ic/softened_king.h"
#include "ic/stellar_component.h"
#include "potential/analytic.h"
#include "potential/factory.h"
#include "units.h"

namespace gcstream::run {
namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

ic::KingParams king_params(const config::RunConfig& cfg) {
  return {cfg.real("Cluster", "W0"), cfg.real("Cluster", "tidal_radius"), cfg.real("Cluster", "mass"),
          cfg.real("Cluster", "particle_mass"), cfg.real("Cluster", "softening")};
}

// The GC's stars: speeds from the King DF in the softened potential (equilibrium under
// the star softening), or from the plain DF (Cluster:softened_df false, as mkking gives).
Particles sample_cluster(const config::RunConfig& cfg, std::uint64_t seed) {
  const ic::KingModel model(king_params(cfg));
  return cfg.boolean("Cluster", "softened_df") ? ic::sample_king_softened(model, seed) : ic::sample(model, seed);
}

// Cluster:launch_direction as a vector for cluster_start_in_subhalo: none (random), or
// the subhalo's position from the Galactic centre, outward or inward.
Vec3 launch_along(const config::RunConfig& cfg, const Vec3& subhalo_position) {
  const std::string d = cfg.string("Cluster", "launch_direction");
  if (d == "outward") return subhalo_position;
  if (d == "inward") return -1.0 * subhalo_position;
  return {};
}

// The five keys a Dehnen component (the subhalo, its stellar halo) shares in its section.
template <class DehnenParams>
DehnenParams dehnen_component(const config::RunConfig& cfg, const char* section) {
  DehnenParams p;
  for (auto [key, field] : {std::pair{"mass", &DehnenParams::mass}, std::pair{"r0", &DehnenParams::r0},
                            std::pair{"gamma", &DehnenParams::gamma},
                            std::pair{"particle_mass", &DehnenParams::particle_mass},
                            std::pair{"softening", &DehnenParams::softening}})
    p.*field = cfg.real(section, key);
  return p;
}

void append(io::Snapshot& s, const Particles& p, io::Component c) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    s.particles.push_back(p.pos[i], p.vel[i], p.mass[i], p.softening[i]);
    s.ids.push_back(s.ids.size() + 1);
    s.components.push_back(c);
  }
}

}  // namespace

Scenario build_scenario(const config::RunConfig& cfg) {
  Scenario sc;
  sc.host = potential::make_host_galaxy(cfg);
  sc.log.push_back(sc.host ? "host galaxy: " + sc.host->name() : "host galaxy: none (isolated run)");
  const std::string ic_file = cfg.string("InitialConditions", "file");
  if (!ic_file.empty()) {
    sc.initial = io::read_snapshot(ic_file);
    sc.initial.time = 0;
    sc.log.push_back("initial conditions read from " + ic_file + " (" + std::to_string(sc.initial.particles.size()) +
                     " particles)");
    return sc;
  }
  const std::uint64_t seed = static_cast<std::uint64_t>(cfg.integer("Seed", "value"));
  const bool subhalo = cfg.has_subhalo();
  const bool cluster = cfg.boolean("Cluster", "enabled");

  // Where the system that orbits the host starts (subhalo, or the GC itself).
  orbit::PhaseSpace orbit_start{};
  if (sc.host) {
    const auto dir_seed = cfg.integer("Orbit", "direction_seed");
    ic::HostOrbitSpec spec{cfg.real("Orbit", "radius"), cfg.real("Orbit", "eccentricity"),
                           dir_seed != 0 ? static_cast<std::uint64_t>(dir_seed) : seed};
    orbit_start = ic::host_orbit_start(*sc.host, spec);
    sc.log.push_back(fmt("host orbit: start at r = %.3f kpc with |v| = %.3f km/s, eccentricity %.2f",
                         norm(orbit_start.x), norm(orbit_start.v), spec.eccentricity));
  }
  const Vec3 plane_normal = sc.host ? cross(orbit_start.x, orbit_start.v) : Vec3{0, 0, 1};

  io::Snapshot& s = sc.initial;
  if (subhalo) {
    auto h = dehnen_component<ic::DehnenSphereParams>(cfg, "Subhalo");
    h.mass_fraction = cfg.real("Subhalo", "mass_fraction");
    h.softened_df = cfg.boolean("Subhalo", "softened_df");
    auto dm = ic::sample_dehnen_sphere(h, seed);
    sc.log.push_back(fmt("subhalo: Dehnen M0 = %.3g Msun, r0 = %.3g kpc, gamma = %.2g, %.0f particles", h.mass, h.r0,
                         h.gamma, static_cast<double>(dm.particles.size())) +
                     fmt(", sampled to r = %.1f kpc (%.2f%% of M0)", dm.truncation_radius, 100 * dm.mass_fraction));
    Particles stars_halo;
    if (cfg.boolean("StellarHalo", "enabled")) {
      const auto st = dehnen_component<ic::StellarComponentParams>(cfg, "StellarHalo");
      stars_halo = ic::sample_stellar_component(st, h, seed + 1).particles;
      sc.log.push_back(fmt("stellar component: Dehnen M = %.3g Msun, r0 = %.3g kpc, %.0f particles", st.mass, st.r0,
                           static_cast<double>(stars_halo.size())));
    }
    Particles gc;
    if (cluster) {
      const ic::KingParams k = king_params(cfg);
      gc = sample_cluster(cfg, seed + 2);
      const potential::Dehnen halo_pot(h.mass, h.r0, h.gamma);
      const auto rel = ic::cluster_start_in_subhalo(halo_pot, cfg.real("Cluster", "r_p"), cfg.real("Cluster", "v_t"),
                                                    plane_normal, dm.truncation_radius, seed + 3,
                                                    launch_along(cfg, orbit_start.x));
      ic::shift_to(gc, {orbit_start.x + rel.x, orbit_start.v + rel.v});
      sc.log.push_back(fmt("cluster: King W0 = %.2g, r_t = %.3g kpc, %.0f stars at r_p = %.3g kpc", k.W0, k.r_t,
                           static_cast<double>(gc.size()), cfg.real("Cluster", "r_p")) +
                       fmt(", v_t = %+.2f km/s (", cfg.real("Cluster", "v_t")) +
                       (cfg.real("Cluster", "v_t") >= 0 ? "prograde)" : "retrograde)") +
                       (cfg.string("Cluster", "launch_direction") == "random"
                            ? std::string()
                            : ", launched " + cfg.string("Cluster", "launch_direction") + " of the subhalo") +
                       (cfg.boolean("Cluster", "softened_df") ? "" : ", plain King DF"));
    }
    // The dwarf (DM + its stars) moves as one system: remove the DM's mean motion from both.
    ic::shift_to(dm.particles, orbit_start);
    if (!stars_halo.pos.empty()) ic::shift_to(stars_halo, orbit_start);
    append(s, dm.particles, io::Component::dark_matter);
    append(s, stars_halo, io::Component::stellar_halo);
    append(s, gc, io::Component::cluster);
  } else if (cluster) {
    const ic::KingParams k = king_params(cfg);
    Particles gc = sample_cluster(cfg, seed + 2);
    ic::shift_to(gc, orbit_start);
    sc.log.push_back(fmt("cluster (in situ): King W0 = %.2g, r_t = %.3g kpc, M = %.3g Msun, %.0f stars", k.W0, k.r_t,
                         k.mass, static_cast<double>(gc.size())) +
                     (cfg.boolean("Cluster", "softened_df") ? "" : ", plain King DF"));
    append(s, gc, io::Component::cluster);
  }
  if (s.particles.size() == 0) throw std::invalid_argument("the configuration has nothing to simulate");
  s.parameters = cfg.flat();
  return sc;
}

}  // namespace gcstream::run
