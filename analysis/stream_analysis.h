#pragma once
// From one snapshot to the paper's observables: the remnants and their masks, the
// observer's view, the stream frame, the track, the per-segment statistics and the
// profiles (docs/physics.md#observables). Each step lives in its own file; this one only
// chains them and decides what is an error (bad input) and what is a result ("too few
// stream stars": the cluster has not made a stream, so no width is invented).
#include <string>
#include <vector>

#include "analysis/linalg.h"
#include "analysis/observer.h"
#include "analysis/profiles.h"
#include "analysis/remnant.h"
#include "analysis/statistics.h"
#include "analysis/stream_frame.h"
#include "analysis/track.h"
#include "analysis/wraps.h"
#include "io/snapshot.h"

namespace gcstream::analysis {

enum class Species { stars, dm, all };
Species parse_species(const std::string& name);  // "stars" | "dm" | "all"
const char* species_name(Species s);

struct AnalysisOptions {
  Species species = Species::stars;  // stars: the GC's (PartType4); dm: PartType1; all: every particle
  Observer observer = schoenrich2010_observer(222.06);  // callers normally pass observer_by_name()
  RemnantOptions remnant;
  TrackOptions track;
  StatisticsOptions statistics;
  WrapOptions wraps;  // stars of another wrap crossing the stream are left out of the statistics
  std::size_t min_stream_stars = 100;  // fewer unmasked particles of the species: no statistics
  double profile_half_range_deg = 10.0, profile_bin_deg = 0.1;
  double counts_bin_deg = 1.0, counts_band_deg = 1.5;
  bool keep_coordinates = false;  // keep phi1/phi2/L_z of every particle (for plots)
};

struct StreamAnalysis {
  double time_gyr = 0;
  Species species = Species::stars;
  std::size_t n_particles = 0, n_species = 0, n_stream = 0;  // n_stream: unmasked particles of the species
  Remnants remnants;
  StreamFrame frame;
  Vec3 gc_stream_coords{}, micro_galaxy_stream_coords{};  // (phi1, phi2, distance) when found
  bool has_track = false;
  Track track;  // fitted to the unmasked cluster stars (the narrow component), else to the species
  WrapSelection wraps;  // of the species' stream stars (when there are enough of them)
  std::vector<StreamStatistics> statistics;  // one per segment length, main-wrap stars only
  bool enough_stream_stars = false;
  std::string message;  // why there are no statistics, when there are none
  Histogram profile_stars, profile_dm, counts;
  // With keep_coordinates: per snapshot particle.
  StreamCoords coords;
  std::vector<double> lz;
};

// Throws std::runtime_error with one line for bad input: no particles of the expected
// types (a snapshot from another code), no particles of the species, fewer than
// options.track.min_stars of them ("too few stars for a track").
StreamAnalysis analyze_snapshot(const io::Snapshot& snapshot, const AnalysisOptions& options, const Linalg& linalg);

}  // namespace gcstream::analysis
