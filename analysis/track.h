#pragma once
// The stream track phi2(phi1): a polynomial fitted to the primary narrow component by
// iterative sigma clipping (docs/physics.md#track). The clipping scale is the robust
// (MAD) scatter of all stars about the current fit, so a broad cocoon or a secondary
// component does not pull the track, and the narrow component defines it.
#include <cstddef>
#include <vector>

#include "analysis/linalg.h"

namespace gcstream::analysis {

struct TrackOptions {
  int degree = 3;
  double clip_sigma = 3.0;   // keep |phi2 - track| < clip_sigma * 1.4826 MAD
  int max_iterations = 20;
  std::size_t min_stars = 30;  // fewer: no track (an error, not a result)
};

struct Track {
  std::vector<double> coefficients;  // in x = (phi1 - centre) / scale, lowest power first
  double centre = 0, scale = 1;      // deg
  double phi1_min = 0, phi1_max = 0;  // range of the stars used (deg)
  double scatter_deg = 0;            // robust scatter about the final track
  std::size_t n_used = 0;
  int iterations = 0;
  double operator()(double phi1_deg) const;
};

// Throws std::runtime_error ("too few stars for a track: ...") below options.min_stars.
Track fit_track(const std::vector<double>& phi1_deg, const std::vector<double>& phi2_deg, const Linalg& linalg,
                const TrackOptions& options = {});

// Path length along the stream in kpc, zero at phi1 = 0 (the remnant), negative
// behind it: the integral of ds = sqrt(D^2 (cos^2 phi2 + phi2'^2) + D'^2) dphi1 along the
// phi2 track and the distance track D(phi1) (angles in radians). Outside a track's
// fitted range the track is held at its end value, so the tails' polynomials are not
// extrapolated. Tabulated once in steps of step_deg, interpolated linearly.
class AlongStream {
 public:
  AlongStream() = default;
  AlongStream(const Track& phi2_track, const Track& distance_track, double phi1_lo_deg, double phi1_hi_deg,
              double step_deg = 0.05);
  double operator()(double phi1_deg) const;

 private:
  double lo_ = 0, step_ = 1;
  std::vector<double> s_;  // at lo_ + k step_
};

// Robust scale 1.4826 * median(|v - median(v)|); 0 for an empty input.
double robust_sigma(std::vector<double> v);

}  // namespace gcstream::analysis
