#pragma once
// The host galaxy of the run a snapshot came from: every snapshot carries its run's used
// parameters, and HostGalaxy:model / galpot_file there name the galaxy
// (potential::make_host_galaxy builds it as the run did). So the analysis of a GalPot
// run measures Jacobi radii and places the Sun in that galaxy, not in DB98.
#include "io/snapshot.h"
#include "potential/factory.h"

namespace gcstream::analysis {

// The default observer's galactocentric radius (Schoenrich et al. 2010 frame), kpc.
constexpr double kSunRadiusKpc = 8.0;

class RunHostGalaxy {
 public:
  // The snapshot's host galaxy, null for an isolated run (HostGalaxy:model none);
  // built again only when a snapshot names another galaxy than the last one.
  // Throws std::runtime_error naming the snapshot's galaxy if it cannot be built (say,
  // a GalPot file that has moved).
  const potential::PotentialPtr& host(const io::Snapshot& snap);
  // v_c(kSunRadiusKpc) for the default observer: of the run's galaxy, or of DB98 model
  // 1 for an isolated run (where the observer is only a viewing convention).
  double circular_speed_at_sun(const io::Snapshot& snap);

 private:
  potential::HostGalaxySpec spec_;
  potential::PotentialPtr host_, db98_;
  bool built_ = false;
};

}  // namespace gcstream::analysis
