#pragma once
// The observer of docs/physics.md#observer: where the Sun sits and moves in the host's
// galactocentric frame, and what it sees of each particle (direction, distance, v_los).
#include <string>
#include <vector>

#include "util/vec3.h"

namespace gcstream::analysis {

struct Observer {
  std::string name;
  Vec3 position;  // galactocentric, kpc
  Vec3 velocity;  // galactocentric, km/s
};

// The default: Sun at (-8, 0, 0) kpc moving at (11.1, v_c(R0) + 12.24, 7.25) km/s
// (Schoenrich et al. 2010 peculiar motion on the host's circular speed at R0 = 8 kpc;
// the host is the run's own galaxy, analysis::RunHostGalaxy).
Observer schoenrich2010_observer(double circular_speed_at_r0);
// astropy's Galactocentric v4.0 preset: 8.122 kpc, z_sun = 20.8 pc, (12.9, 245.6, 7.78) km/s.
Observer astropy_v4_observer();
// "schoenrich2010" (default, on the host's v_c(8 kpc)) or "astropy-v4" (fixed
// velocity); throws a one-line error otherwise.
Observer observer_by_name(const std::string& name, double circular_speed_at_r0);

// What the observer sees: unit vectors towards the particles, heliocentric distances
// (kpc) and line-of-sight velocities (km/s, positive receding, relative to the Sun).
struct SkyView {
  std::vector<Vec3> direction;
  std::vector<double> distance;
  std::vector<double> v_los;
};
SkyView observe(const Observer& sun, const std::vector<Vec3>& position, const std::vector<Vec3>& velocity);

// L_z = x v_y - y v_x (galactocentric), kpc km/s.
inline double angular_momentum_z(const Vec3& x, const Vec3& v) { return x.x * v.y - x.y * v.x; }

}  // namespace gcstream::analysis
