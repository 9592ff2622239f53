#include "analysis/observer.h"

#include <cmath>
#include <stdexcept>


namespace gcstream::analysis {

Observer schoenrich2010_observer(double circular_speed_at_r0) {
  return {"schoenrich2010", {-8.0, 0.0, 0.0}, {11.1, circular_speed_at_r0 + 12.24, 7.25}};
}

Observer astropy_v4_observer() {
  const double d = 8.122, z = 0.0208;
  return {"astropy-v4", {-std::sqrt(d * d - z * z), 0.0, z}, {12.9, 245.6, 7.78}};
}

Observer observer_by_name(const std::string& name, double circular_speed_at_r0) {
  if (name.empty() || name == "schoenrich2010") return schoenrich2010_observer(circular_speed_at_r0);
  if (name == "astropy-v4") return astropy_v4_observer();
  throw std::runtime_error("unknown observer '" + name + "' (expected schoenrich2010 or astropy-v4)");
}

SkyView observe(const Observer& sun, const std::vector<Vec3>& position, const std::vector<Vec3>& velocity) {
  SkyView view;
  const std::size_t n = position.size();
  view.direction.resize(n);
  view.distance.resize(n);
  view.v_los.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 r = position[i] - sun.position;
    const double d = norm(r);
    const Vec3 u = d > 0 ? (1 / d) * r : Vec3{1, 0, 0};
    view.direction[i] = u;
    view.distance[i] = d;
    view.v_los[i] = dot(velocity[i] - sun.velocity, u);
  }
  return view;
}

}  // namespace gcstream::analysis
