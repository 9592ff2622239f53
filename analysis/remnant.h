#pragma once
// The bound structures that must not enter the stream statistics
// (docs/physics.md#remnants): the GC remnant (density peak of the cluster stars and the
// stars bound to it) and a micro-galaxy (cluster stars still bound to a surviving
// subhalo). Boundness uses the spherical potential of the bound set about its centre,
// iterated until the set is stable (O(N log N), fine for 1e6 DM particles), and only
// particles within the Jacobi radius r_J = (G m r^2 / (2 v_c^2))^(1/3) (flat rotation
// curve) count: beyond it the host's tides unbind what the clump's own potential would
// hold, e.g. stream stars that happen to co-move past a subhalo. Around the GC remnant a
// fixed mask radius (0.2 kpc by default, the reference runs' choice) is applied as well.
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "io/snapshot.h"

namespace gcstream::analysis {

struct Clump {
  Vec3 centre;    // kpc, galactocentric
  Vec3 velocity;  // km/s, of the bound core
  double bound_mass = 0;                // Msun, of the particles listed in `members`
  std::size_t bound_count = 0;
  double half_mass_radius = 0;          // kpc, of the members
  double mask_radius = 0;               // kpc: every particle closer than this is masked
  double jacobi_radius = 0;             // kpc, members lie within it
  std::vector<std::size_t> members;     // snapshot indices of the bound particles
};

struct RemnantOptions {
  double gc_cell_kpc = 0.05;            // cell of the density-peak search for the GC
  double gc_search_radius_kpc = 0.5;    // stars farther from the peak are never GC members (~2 r_J)
  double gc_mask_radius_kpc = 0.2;      // mask around the GC remnant
  std::size_t min_gc_stars = 20;        // fewer bound stars: the GC has dissolved
  double subhalo_cell_kpc = 0.5;
  double subhalo_search_radius_kpc = 5.0;
  std::size_t min_subhalo_particles = 100;  // fewer bound DM particles: the subhalo has dissolved
  std::size_t min_micro_galaxy_stars = 10;
  // Host circular speed (km/s) at galactocentric radius r (kpc), for the Jacobi radius;
  // empty: 190 km/s, DB98 model 1 at 60 kpc. The CLI passes the host's own curve.
  std::function<double(double)> circular_speed;
};

struct Remnants {
  std::optional<Clump> gc;
  std::optional<Clump> subhalo;       // the bound DM (reported, masked for --species dm)
  std::optional<Clump> micro_galaxy;  // cluster stars bound to the subhalo but not to the GC
  std::size_t cluster_stars = 0;
  std::vector<char> masked;           // per snapshot particle: 1 inside a GC or micro-galaxy mask, or bound DM
};

Remnants find_remnants(const io::Snapshot& snapshot, const RemnantOptions& options = {});

// Building blocks, exposed for the tests.
// The centre of the densest cubic cell of the listed particles, refined by shrinking
// spheres within `search_radius` of it.
Vec3 density_peak(const Particles& p, const std::vector<std::size_t>& index, double cell, double search_radius);
// Indices (of `candidates`) bound to the spherical potential of the bound set about
// `centre`; `velocity` returns the mean velocity of its core, the innermost
// `core_fraction` of the bound set (at least 32 particles). Candidates dominated by
// debris (a whole run's DM, not those within a Jacobi radius) need a small fraction:
// debris in the core sample drags the velocity off and unbinds everything.
std::vector<std::size_t> bound_set(const Particles& p, const std::vector<std::size_t>& candidates, const Vec3& centre,
                                   Vec3& velocity, double core_fraction = 0.5);

}  // namespace gcstream::analysis
