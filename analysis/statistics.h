#pragma once
// Per-segment stream statistics (physics.md section 8): in segments along phi1,
//   w          = dispersion of Delta phi2 (about the track, radians) x the segment's
//                mean heliocentric distance,
//   sigma_Lz   = dispersion of L_z = x v_y - y v_x,
//   sigma_vlos = dispersion of v_los,
// each averaged over segments, with the standard deviation over segments as its
// uncertainty. Within a segment every quantity is taken about a straight line in
// phi1 (fitted there), so along-stream gradients -- the energy-L_z sorting of the
// tails, the projection of the orbital velocity and the solar reflex on v_los, a
// track that misses a local wiggle -- do not inflate the dispersions; outliers
// beyond clip_sigma (another wrap crossing the segment) are clipped iteratively.
//
// Segment length: default 5 degrees (the length of the reference runs of physics.md
// section 9); any list of lengths, or a fixed number of stars per segment instead.
// The length matters on broad accreted streams (SCu: w = 206, 326, 470 pc for 5, 10,
// 20 deg) and hardly on narrow in-situ ones.
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace gcstream::analysis {

// The unmasked stream particles, already in the stream frame.
struct StreamSample {
  std::vector<double> phi1_deg;
  std::vector<double> dphi2_deg;  // phi2 - track(phi1)
  std::vector<double> distance_kpc;
  std::vector<double> lz;    // kpc km/s
  std::vector<double> vlos;  // km/s
  std::size_t size() const { return phi1_deg.size(); }
};

struct StatisticsOptions {
  std::vector<double> segment_deg{5.0};  // one statistics set per length
  std::size_t stars_per_segment = 0;     // > 0: segments of this many stars instead of degrees
  std::size_t min_stars_per_segment = 20;  // sparser segments are skipped
  std::size_t min_segments = 2;            // fewer usable segments: no estimate
  double clip_sigma = 4.0;               // 0: no clipping
};

struct Estimate {
  double value = std::numeric_limits<double>::quiet_NaN();
  double err = std::numeric_limits<double>::quiet_NaN();  // standard deviation over segments
  bool valid() const { return std::isfinite(value); }
};

struct SegmentStatistics {
  double phi1_lo = 0, phi1_hi = 0;  // deg
  std::size_t n = 0;
  double distance_kpc = 0;
  double w_pc = 0, sigma_lz = 0, sigma_vlos = 0;
};

struct StreamStatistics {
  std::string segmentation;  // "5 deg" or "200 stars"
  double segment_deg = 0;    // 0 when segments hold a fixed number of stars
  std::size_t stars_per_segment = 0;
  std::vector<SegmentStatistics> segments;
  Estimate w_pc, sigma_lz, sigma_vlos;
  bool valid() const { return w_pc.valid(); }
};

// One StreamStatistics per segment length (or one for stars_per_segment).
std::vector<StreamStatistics> stream_statistics(const StreamSample& sample, const StatisticsOptions& options = {});

// Dispersion of q about a least-squares line in t, with (n - 2) degrees of freedom and
// iterative clipping at clip_sigma (0: none). NaN for fewer than 3 points.
double detrended_dispersion(const std::vector<double>& t, const std::vector<double>& q, double clip_sigma);

}  // namespace gcstream::analysis
