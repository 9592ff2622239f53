// For tests/python/test_frames_astropy.py: gcstream's observer and stream frame applied
// to particles read from stdin, one "x y z vx vy vz" line each (galactocentric kpc,
// km/s). Usage: observer_dump OBSERVER (schoenrich2010 | astropy-v4).
// Prints the Sun ("sun x y z vx vy vz"), the fitted stream frame ("frame" and its nine
// rotation entries: phi1 = 0 direction, phi1 = 90 deg direction, pole), then one line
// per particle: "ux uy uz distance v_los phi1_deg phi2_deg" (unit vector in
// galactocentric axes) and what analysis/icrs.h makes of it, "ra_deg dec_deg
// distance_kpc pm_ra_cosdec_mas_yr pm_dec_mas_yr radial_velocity_kms", all with 17
// significant digits.
#include <cstdio>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "analysis/icrs.h"
#include "analysis/linalg.h"
#include "analysis/observer.h"
#include "analysis/run_host.h"
#include "analysis/stream_frame.h"

using namespace gcstream;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: observer_dump OBSERVER < particles.txt\n");
    return 2;
  }
  try {
    // The Sun on DB98 model 1, the default host (a snapshot without parameters).
    const analysis::Observer sun =
        analysis::observer_by_name(argv[1], analysis::RunHostGalaxy().circular_speed_at_sun(io::Snapshot{}));
    std::vector<Vec3> pos, vel;
    double x, y, z, vx, vy, vz;
    while (std::cin >> x >> y >> z >> vx >> vy >> vz) pos.push_back({x, y, z}), vel.push_back({vx, vy, vz});
    if (!std::cin.eof() || pos.empty()) throw std::runtime_error("stdin: expected lines of 6 numbers");
    const analysis::SkyView view = analysis::observe(sun, pos, vel);
    std::vector<Vec3> helio_vel(vel.size());
    for (std::size_t i = 0; i < vel.size(); ++i) helio_vel[i] = vel[i] - sun.velocity;
    const analysis::Linalg& linalg = analysis::cpu_linalg();
    const Vec3 pole = analysis::orient_pole(analysis::fit_pole(view.direction, linalg), view.direction, helio_vel);
    const analysis::StreamFrame frame = analysis::median_stream_frame(pole, view.direction);
    const analysis::StreamCoords sc = analysis::to_stream_coords(frame, view.direction, linalg);
    const analysis::IcrsFrame icrs = analysis::icrs_frame(sun);

    std::printf("sun %.17g %.17g %.17g %.17g %.17g %.17g\n", sun.position.x, sun.position.y, sun.position.z,
                sun.velocity.x, sun.velocity.y, sun.velocity.z);
    std::printf("frame");
    for (double r : frame.rotation) std::printf(" %.17g", r);
    std::printf("\n");
    for (std::size_t i = 0; i < pos.size(); ++i) {
      const Vec3& u = view.direction[i];
      const analysis::IcrsAstrometry sky = analysis::to_icrs(icrs, pos[i], vel[i]);
      std::printf("%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", u.x, u.y, u.z,
                  view.distance[i], view.v_los[i], sc.phi1_deg[i], sc.phi2_deg[i], sky.ra_deg, sky.dec_deg,
                  sky.distance_kpc, sky.pm_ra_cosdec_mas_yr, sky.pm_dec_mas_yr, sky.radial_velocity_kms);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "observer_dump: %s\n", e.what());
    return 1;
  }
  return 0;
}
