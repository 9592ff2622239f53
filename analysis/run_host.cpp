#include "analysis/run_host.h"

#include <stdexcept>

namespace gcstream::analysis {

const potential::PotentialPtr& RunHostGalaxy::host(const io::Snapshot& snap) {
  const auto spec = potential::HostGalaxySpec::from_parameters(snap.parameters);
  if (!built_ || spec != spec_) {
    try {
      host_ = potential::make_host_galaxy(spec);
    } catch (const std::exception& e) {
      throw std::runtime_error("the run's host galaxy (" + spec.label() + "): " + e.what());
    }
    spec_ = spec;
    built_ = true;
  }
  return host_;
}

double RunHostGalaxy::circular_speed_at_sun(const io::Snapshot& snap) {
  if (const auto& h = host(snap)) return h->circular_speed(kSunRadiusKpc);
  if (!db98_) db98_ = potential::make_host_galaxy(potential::HostGalaxySpec{});
  return db98_->circular_speed(kSunRadiusKpc);
}

}  // namespace gcstream::analysis
