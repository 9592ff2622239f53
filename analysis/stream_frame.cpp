#include "analysis/stream_frame.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gcstream::analysis {

Vec3 fit_pole(const std::vector<Vec3>& directions, const Linalg& linalg) {
  if (directions.size() < 2) throw std::runtime_error("stream frame: fewer than 2 stars to fit a great circle");
  return symmetric_eigen(linalg.moment_tensor(directions)).vectors[0];
}

Vec3 orient_pole(const Vec3& pole, const std::vector<Vec3>& directions, const std::vector<Vec3>& helio_velocity) {
  Vec3 spin;
  for (std::size_t i = 0; i < directions.size(); ++i) spin += cross(directions[i], helio_velocity[i]);
  return dot(spin, pole) < 0 ? -1.0 * pole : pole;
}

StreamFrame make_stream_frame(const Vec3& pole_in, const Vec3& origin) {
  const Vec3 pole = (1 / norm(pole_in)) * pole_in;
  Vec3 x = origin - dot(origin, pole) * pole;
  if (norm(x) < 1e-12) {  // origin at the pole: any direction on the circle will do
    x = std::fabs(pole.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    x = x - dot(x, pole) * pole;
  }
  x = (1 / norm(x)) * x;
  const Vec3 y = cross(pole, x);
  return {{x.x, x.y, x.z, y.x, y.y, y.z, pole.x, pole.y, pole.z}};
}

StreamFrame median_stream_frame(const Vec3& pole, const std::vector<Vec3>& directions) {
  Vec3 mean;
  for (const auto& n : directions) mean += n;
  StreamFrame frame = make_stream_frame(pole, mean);
  if (directions.empty()) return frame;
  std::vector<double> phi1(directions.size());
  for (std::size_t i = 0; i < directions.size(); ++i) {
    const Vec3 r = analysis::apply(frame.rotation, directions[i]);
    phi1[i] = std::atan2(r.y, r.x);
  }
  auto mid = phi1.begin() + static_cast<std::ptrdiff_t>(phi1.size() / 2);
  std::nth_element(phi1.begin(), mid, phi1.end());
  const Vec3 x = frame.origin(), y{frame.rotation[3], frame.rotation[4], frame.rotation[5]};
  return make_stream_frame(pole, std::cos(*mid) * x + std::sin(*mid) * y);
}

StreamCoords to_stream_coords(const StreamFrame& frame, const std::vector<Vec3>& directions, const Linalg& linalg) {
  const auto rotated = linalg.rotate(frame.rotation, directions);
  StreamCoords c;
  c.phi1_deg.resize(rotated.size());
  c.phi2_deg.resize(rotated.size());
  for (std::size_t i = 0; i < rotated.size(); ++i) {
    const Vec3& r = rotated[i];
    c.phi1_deg[i] = std::atan2(r.y, r.x) * deg_per_rad;
    c.phi2_deg[i] = std::asin(std::clamp(r.z / norm(r), -1.0, 1.0)) * deg_per_rad;
  }
  return c;
}

}  // namespace gcstream::analysis
