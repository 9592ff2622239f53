#pragma once
#include <cstdint>

#include "orbit/orbit_integrator.h"
#include "potential/potential.h"
#include "util/particles.h"

namespace gcstream::ic {

// Where a system (subhalo, or an in-situ GC) starts in the host galaxy.
struct HostOrbitSpec {
  double radius = 60;        // kpc from the Galactic centre (the apocentre if eccentric)
  double eccentricity = 0;   // (r_apo - r_peri)/(r_apo + r_peri); 0: circular
  std::uint64_t seed = 1;    // random launch direction (uniform on the sphere) and tangent
};

// The start of the orbit: position at `radius` in a random direction, velocity
// tangential in a random direction, with the circular speed there or the speed that
// gives the requested eccentricity (found by integrating the orbit in `host`).
orbit::PhaseSpace host_orbit_start(const potential::Potential& host, const HostOrbitSpec& spec);

// The GC's start inside the subhalo's rest frame: at distance r_p along a direction in
// the plane of the subhalo's host orbit (normal `plane_normal`), with tangential speed
// |v_t| in that plane, v_t > 0 prograde (angular momentum along plane_normal). The
// direction is random (seeded) unless `along` is non-zero: then it is along's part in
// the plane (the launch-geometry tests: outward of the subhalo, along its position
// from the Galactic centre). Refused if r_p exceeds r_max (the subhalo's sampled
// radius) or |v_t| reaches the local escape speed sqrt(2 Psi(r_p)).
orbit::PhaseSpace cluster_start_in_subhalo(const potential::Potential& subhalo, double r_p, double v_t,
                                           const Vec3& plane_normal, double r_max, std::uint64_t seed,
                                           const Vec3& along = {});

// Removes the mass-weighted mean velocity of p (the system's centre-of-mass motion),
// then moves it to the phase-space point `to`.
void shift_to(Particles& p, const orbit::PhaseSpace& to);

}  // namespace gcstream::ic
