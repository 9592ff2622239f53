#pragma once
// The great-circle stream frame of docs/physics.md#stream-frame: the pole is the unit
// eigenvector with the smallest eigenvalue of sum_i n_i n_i^T over heliocentric unit
// vectors; phi1 runs along the great circle (zero at a chosen direction, increasing in
// the direction of motion) and phi2 is the latitude above it.
#include <vector>

#include "analysis/linalg.h"

namespace gcstream::analysis {

struct StreamFrame {
  Mat3 rotation{};  // rows: phi1 = 0 direction, phi1 = 90 deg direction, pole
  Vec3 pole() const { return {rotation[6], rotation[7], rotation[8]}; }
  Vec3 origin() const { return {rotation[0], rotation[1], rotation[2]}; }
};

// The best-fitting great circle's pole (sign arbitrary).
Vec3 fit_pole(const std::vector<Vec3>& directions, const Linalg& linalg);

// Flips `pole` so that phi1 increases along the mean sky motion sum n_i x v_i
// (v heliocentric), making "leading" and "trailing" reproducible.
Vec3 orient_pole(const Vec3& pole, const std::vector<Vec3>& directions, const std::vector<Vec3>& helio_velocity);

// The frame with `pole` and phi1 = 0 at `origin` projected onto the great circle.
StreamFrame make_stream_frame(const Vec3& pole, const Vec3& origin);

// The frame with phi1 = 0 at the median phi1 of the given directions (used when no
// GC remnant survives).
StreamFrame median_stream_frame(const Vec3& pole, const std::vector<Vec3>& directions);

// phi1 in (-180, 180] and phi2 in [-90, 90], degrees.
struct StreamCoords {
  std::vector<double> phi1_deg;
  std::vector<double> phi2_deg;
};
StreamCoords to_stream_coords(const StreamFrame& frame, const std::vector<Vec3>& directions, const Linalg& linalg);

inline constexpr double deg_per_rad = 57.29577951308232;

}  // namespace gcstream::analysis
