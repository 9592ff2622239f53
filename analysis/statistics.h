#pragma once
// Per-segment stream statistics (docs/physics.md#dispersions, the paper's Sec. 2): in segments
// along the stream,
//   w          = dispersion of Delta phi2 (about the track, radians) x the segment's
//                mean heliocentric distance,
//   sigma_Lz   = dispersion of L_z = x v_y - y v_x,
//   sigma_vlos = dispersion of v_los,
// each averaged over segments, with the standard deviation over segments as its
// uncertainty. Within a segment every quantity is taken about a least-squares line in
// phi1 through all its stars (the local smooth trend: the energy-L_z sorting of the
// tails, the projection of the orbital velocity and the solar reflex on v_los, a
// track that misses a local wiggle), so along-stream gradients do not inflate the
// dispersions.
//
// Definitions ("definition" in the JSON):
//   "plain" (default): the paper's -- the plain dispersion of every star of the
//     segment, with (n - 2) degrees of freedom; no clipping, so a broad cocoon counts
//     in full. The remnant masks and the other-wrap cut (wraps.h) are the only stars
//     left out.
//   "clipped N sigma": outliers beyond N sigma of the line removed iteratively (the
//     estimator of earlier versions, N = 4); it trims the cocoon's tails and gives
//     1.3-1.7x smaller numbers on accreted streams.
// Each segment's and the stacked transverse profile are also split into a narrow
// component and a cocoon (decomposition.h), always on the unclipped residuals.
//
// Segments: 5 degrees of phi1 by default (the length of the reference runs of
// docs/physics.md#reference-results), edges at multiples of the length from phi1 = 0; or lengths in
// kpc along the stream (AlongStream in track.h), also from the remnant; or a fixed
// number of stars. The length matters on broad accreted streams (SCu: w = 206, 326,
// 470 pc for 5, 10, 20 deg) and hardly on narrow in-situ ones.
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "analysis/decomposition.h"

namespace gcstream::analysis {

// The unmasked stream particles, already in the stream frame.
struct StreamSample {
  std::vector<double> phi1_deg;
  std::vector<double> dphi2_deg;  // phi2 - track(phi1)
  std::vector<double> distance_kpc;
  std::vector<double> lz;    // kpc km/s
  std::vector<double> vlos;  // km/s
  std::vector<double> along_kpc;  // path length along the stream; needed only for segment_kpc
  std::size_t size() const { return phi1_deg.size(); }
};

struct StatisticsOptions {
  std::vector<double> segment_deg{5.0};  // one statistics set per length
  std::vector<double> segment_kpc;       // non-empty: lengths along the stream instead of degrees
  std::size_t stars_per_segment = 0;     // > 0: segments of this many stars instead of either
  std::size_t min_stars_per_segment = 20;  // sparser segments are skipped
  std::size_t min_segments = 2;            // fewer usable segments: no estimate
  double clip_sigma = 0.0;               // 0: the plain dispersion (default); > 0: clipped at this many sigma
  DecompositionOptions decomposition;   // of the stacked profile
  std::size_t segment_profile_max_stars = 5000;  // each segment's own decomposition: a strided subsample beyond
};

// "plain" or "clipped 4 sigma".
std::string statistic_definition(double clip_sigma);

// The labels of the segmentations stream_statistics returns, in its order ("5 deg",
// "2 kpc", "200 stars").
std::vector<std::string> segmentation_labels(const StatisticsOptions& options);

struct Estimate {
  double value = std::numeric_limits<double>::quiet_NaN();
  double err = std::numeric_limits<double>::quiet_NaN();  // standard deviation over segments
  bool valid() const { return std::isfinite(value); }
};

struct SegmentStatistics {
  double phi1_lo = 0, phi1_hi = 0;  // deg (the members' range for kpc and star-count segments)
  double along_lo_kpc = 0, along_hi_kpc = 0;  // kpc segments only
  std::size_t n = 0;
  double distance_kpc = 0;
  double w_pc = 0, sigma_lz = 0, sigma_vlos = 0;
  Decomposition profile;  // narrow component and cocoon of this segment
};

struct StreamStatistics {
  std::string segmentation;  // "5 deg", "2 kpc" or "200 stars"
  std::string definition;    // statistic_definition(clip_sigma)
  double segment_deg = 0;    // 0 unless segments are angles
  double segment_kpc = 0;    // 0 unless segments are lengths along the stream
  std::size_t stars_per_segment = 0;
  std::vector<SegmentStatistics> segments;
  Estimate w_pc, sigma_lz, sigma_vlos;
  // The transverse offsets (pc, about each segment's line) of every star of the used
  // segments, decomposed together.
  Decomposition stacked;
  // Segments whose own profile is two-component, of those with a fit: a check on the
  // stacked verdict where the width changes along the stream (a stack of different
  // widths is itself heavy-tailed).
  std::size_t n_segments_two_components = 0, n_segments_fitted = 0;
  bool valid() const { return w_pc.valid(); }
};

// One StreamStatistics per segment length (or one for stars_per_segment).
// Throws std::invalid_argument when segment_kpc is set but the sample has no along_kpc.
std::vector<StreamStatistics> stream_statistics(const StreamSample& sample, const StatisticsOptions& options = {});

// Dispersion of q about a least-squares line in t, with (n - 2) degrees of freedom and
// iterative clipping at clip_sigma (0: none). NaN for fewer than 3 points.
double detrended_dispersion(const std::vector<double>& t, const std::vector<double>& q, double clip_sigma);

// q minus its least-squares line in t (all points; q itself for fewer than 2).
std::vector<double> line_residuals(const std::vector<double>& t, const std::vector<double>& q);

}  // namespace gcstream::analysis
