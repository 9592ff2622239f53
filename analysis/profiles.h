#pragma once
// Density profiles of a stream (docs/physics.md#profiles, the paper's Figs. 6 and 7):
// the transverse profile, a histogram of Delta phi2 about the narrow-component track
// (stars for the narrow peak and cocoon, DM as the proxy of a dwarf-galaxy stream),
// and the star counts along phi1 within a band about the track, with Poisson errors.
#include <vector>

namespace gcstream::analysis {

struct Histogram {
  std::vector<double> edges;   // deg, size = counts.size() + 1
  std::vector<double> counts;  // particles per bin
  std::vector<double> errors;  // Poisson: sqrt(counts)
  double total = 0;            // particles in range
};

// Counts of `values` in bins of `bin` over [lo, hi).
Histogram histogram(const std::vector<double>& values, double lo, double hi, double bin);

// Delta phi2 histogram over [-half_range, half_range) in bins of bin_deg.
Histogram transverse_profile(const std::vector<double>& dphi2_deg, double half_range_deg = 10.0, double bin_deg = 0.1);

// Counts along phi1 of the particles with |Delta phi2| < band_deg (default 1.5 deg, the
// paper's window). Taken about the track rather than phi2 = 0 so that a curving stream
// stays inside the band; for a great-circle stream the two agree.
Histogram counts_along_stream(const std::vector<double>& phi1_deg, const std::vector<double>& dphi2_deg,
                              double bin_deg = 1.0, double band_deg = 1.5);

}  // namespace gcstream::analysis
