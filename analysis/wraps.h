#pragma once
// Which stream stars belong to the main wrap. Where a stream is long enough to wrap
// around the host, another wrap (stars at a different orbital phase) can cross a
// segment on the sky; those stars are not part of this stretch of stream and would
// inflate every dispersion. They are told apart by heliocentric distance: a distance
// track D(phi1), a polynomial fitted with the same MAD clipping as the phi2 track (so
// the dense main wrap defines it), and the depth residuals d - D(phi1). Their scale
// sigma_depth is the plain RMS of the residuals inside the window, iterated from the
// robust (MAD) scale upwards, so the whole cocoon (whose depth spread is of the order of
// its transverse width) takes part in it; a star is of another wrap when
//   |d - D(phi1)| > max(window_sigma * sigma_depth, min_window_kpc).
// With the default 10 sigma a cocoon of any fraction above ~10% keeps > 99.9% of its
// stars, and a wrap crossing a few kpc away goes. A wrap crossing at the same distance
// cannot be told apart by position and stays in.
#include <cstddef>
#include <vector>

#include "analysis/linalg.h"
#include "analysis/track.h"

namespace gcstream::analysis {

struct WrapOptions {
  double window_sigma = 10;    // 0: keep every star (no wrap exclusion)
  double min_window_kpc = 1.0;  // the distance track's misfit must not cut a narrow stream
  int distance_degree = 5;     // distance varies more along an eccentric orbit than phi2
  std::size_t max_track_stars = 50000;  // the distance track from every k-th star beyond this
};

struct WrapSelection {
  bool applied = false;   // false with window_sigma = 0: every star kept
  Track distance_track;  // D(phi1), kpc (fitted either way)
  double depth_sigma_kpc = 0, window_kpc = 0;
  std::vector<char> main;  // per input star: 1 main wrap, 0 another wrap
  std::size_t n_other = 0;
};

// phi1 (deg) and heliocentric distance (kpc) of the stream stars. Throws like
// fit_track for fewer than its minimum of stars.
WrapSelection select_main_wrap(const std::vector<double>& phi1_deg, const std::vector<double>& distance_kpc,
                               const Linalg& linalg, const WrapOptions& options = {});

}  // namespace gcstream::analysis
