#include "analysis/stream_analysis.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "units.h"

namespace gcstream::analysis {

Species parse_species(const std::string& name) {
  if (name == "stars") return Species::stars;
  if (name == "dm") return Species::dm;
  if (name == "all") return Species::all;
  throw std::runtime_error("unknown species '" + name + "' (expected stars, dm or all)");
}

const char* species_name(Species s) {
  switch (s) {
    case Species::stars: return "stars";
    case Species::dm: return "dm";
    default: return "all";
  }
}

namespace {

bool is_species(io::Component c, Species s) {
  if (s == Species::stars) return c == io::Component::cluster;
  if (s == Species::dm) return c == io::Component::dark_matter;
  return true;
}

void check_expected_groups(const io::Snapshot& s) {
  int counts[io::num_part_types] = {};
  for (auto c : s.components)
    if (static_cast<int>(c) < io::num_part_types) ++counts[static_cast<int>(c)];
  if (counts[1] + counts[3] + counts[4] > 0) return;
  std::string found;
  for (int t = 0; t < io::num_part_types; ++t)
    if (counts[t]) found += (found.empty() ? "PartType" : ", PartType") + std::to_string(t);
  throw std::runtime_error("no PartType1 (DM), PartType3 or PartType4 (GC stars) particles, only " + found +
                           ": not a gcstream-layout snapshot");
}

Vec3 sky_coords(const StreamFrame& frame, const Observer& sun, const Vec3& x) {
  const Vec3 r = x - sun.position;
  const Vec3 u = analysis::apply(frame.rotation, (1 / norm(r)) * r);
  return {std::atan2(u.y, u.x) * deg_per_rad, std::asin(std::max(-1.0, std::min(1.0, u.z))) * deg_per_rad, norm(r)};
}

}  // namespace

StreamAnalysis analyze_snapshot(const io::Snapshot& snap, const AnalysisOptions& o, const Linalg& linalg) {
  const Particles& p = snap.particles;
  if (p.size() == 0) throw std::runtime_error("the snapshot holds no particles");
  check_expected_groups(snap);
  StreamAnalysis a;
  a.time_gyr = snap.time * units::time_unit_gyr;
  a.species = o.species;
  a.n_particles = p.size();
  std::vector<std::size_t> species, cluster;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (is_species(snap.components[i], o.species)) species.push_back(i);
    if (snap.components[i] == io::Component::cluster) cluster.push_back(i);
  }
  a.n_species = species.size();
  if (species.empty())
    throw std::runtime_error(o.species == Species::stars
                                 ? "no globular-cluster stars (PartType4) in the snapshot; try --species dm or all"
                                 : std::string("no particles of species '") + species_name(o.species) + "'");
  if (species.size() < o.track.min_stars)
    throw std::runtime_error("too few stars for a track: " + std::to_string(species.size()) + " particles of species '" +
                             species_name(o.species) + "' (need at least " + std::to_string(o.track.min_stars) + ")");

  a.remnants = find_remnants(snap, o.remnant);
  const SkyView view = observe(o.observer, p.pos, p.vel);
  auto unmasked = [&](const std::vector<std::size_t>& idx) {
    std::vector<std::size_t> out;
    for (std::size_t i : idx)
      if (!a.remnants.masked[i]) out.push_back(i);
    return out;
  };
  const auto stream_species = unmasked(species);
  a.n_stream = stream_species.size();
  // The frame and the narrow-component track come from the GC's stream stars when there
  // are enough of them (DM profiles are measured about the stars' track), else from the species.
  auto frame_set = unmasked(cluster);
  if (frame_set.size() < o.track.min_stars) frame_set = stream_species;
  if (frame_set.size() < o.track.min_stars) frame_set = cluster.size() >= o.track.min_stars ? cluster : species;
  std::vector<Vec3> n, v;
  for (std::size_t i : frame_set) n.push_back(view.direction[i]), v.push_back(p.vel[i] - o.observer.velocity);
  const Vec3 pole = orient_pole(fit_pole(n, linalg), n, v);
  a.frame = a.remnants.gc ? make_stream_frame(pole, a.remnants.gc->centre - o.observer.position)
                          : median_stream_frame(pole, n);
  if (a.remnants.gc) a.gc_stream_coords = sky_coords(a.frame, o.observer, a.remnants.gc->centre);
  if (a.remnants.micro_galaxy)
    a.micro_galaxy_stream_coords = sky_coords(a.frame, o.observer, a.remnants.micro_galaxy->centre);

  StreamCoords coords = to_stream_coords(a.frame, view.direction, linalg);
  auto gather = [](const std::vector<double>& v, const std::vector<std::size_t>& idx) {
    std::vector<double> out(idx.size());
    for (std::size_t k = 0; k < idx.size(); ++k) out[k] = v[idx[k]];
    return out;
  };
  const std::size_t used_stars = frame_set.size();
  const bool enough = a.n_stream >= o.min_stream_stars;
  if (enough || used_stars >= o.track.min_stars) {
    a.track = fit_track(gather(coords.phi1_deg, frame_set), gather(coords.phi2_deg, frame_set), linalg, o.track);
    a.has_track = true;
  }
  if (!enough) {
    char line[320];
    std::snprintf(line, sizeof line,
                  "too few stream stars: %zu of %zu %s (%.1f%%) lie outside the remnant masks (need %zu); the rest are "
                  "bound to the GC remnant or within %.2f kpc of it, so no width is reported",
                  a.n_stream, a.n_species, o.species == Species::dm ? "DM particles" : "stars",
                  100.0 * a.n_stream / a.n_species, o.min_stream_stars, o.remnant.gc_mask_radius_kpc);
    a.message = line;
  } else {
    // The main wrap only (wraps.h); the species' own track for its statistics (the
    // stars' one when the species is stars).
    a.wraps = select_main_wrap(gather(coords.phi1_deg, stream_species), gather(view.distance, stream_species), linalg,
                               o.wraps);
    std::vector<std::size_t> main_wrap;
    for (std::size_t k = 0; k < stream_species.size(); ++k)
      if (a.wraps.main[k]) main_wrap.push_back(stream_species[k]);
    const Track species_track =
        frame_set == stream_species
            ? a.track
            : fit_track(gather(coords.phi1_deg, stream_species), gather(coords.phi2_deg, stream_species), linalg, o.track);
    StreamSample s;
    for (std::size_t i : main_wrap) {
      s.phi1_deg.push_back(coords.phi1_deg[i]);
      s.dphi2_deg.push_back(coords.phi2_deg[i] - species_track(coords.phi1_deg[i]));
      s.distance_kpc.push_back(view.distance[i]);
      s.lz.push_back(angular_momentum_z(p.pos[i], p.vel[i]));
      s.vlos.push_back(view.v_los[i]);
    }
    if (!o.statistics.segment_kpc.empty() && !s.phi1_deg.empty()) {
      const auto [lo, hi] = std::minmax_element(s.phi1_deg.begin(), s.phi1_deg.end());
      const AlongStream along(species_track, a.wraps.distance_track, *lo, *hi);
      for (double phi1 : s.phi1_deg) s.along_kpc.push_back(along(phi1));
    }
    a.statistics = stream_statistics(s, o.statistics);
    a.enough_stream_stars = false;
    for (const auto& st : a.statistics) a.enough_stream_stars = a.enough_stream_stars || st.valid();
    if (!a.enough_stream_stars)
      a.message = "too few stream stars per segment: " + std::to_string(a.n_stream) +
                  " stream stars, but fewer than " + std::to_string(o.statistics.min_segments) + " segments hold " +
                  std::to_string(o.statistics.min_stars_per_segment) + " or more";
  }
  if (a.has_track) {
    std::vector<double> phi1, dstar, ddm;
    for (std::size_t i : unmasked(cluster)) {
      phi1.push_back(coords.phi1_deg[i]);
      dstar.push_back(coords.phi2_deg[i] - a.track(coords.phi1_deg[i]));
    }
    for (std::size_t i = 0; i < p.size(); ++i)
      if (snap.components[i] == io::Component::dark_matter && !a.remnants.masked[i])
        ddm.push_back(coords.phi2_deg[i] - a.track(coords.phi1_deg[i]));
    a.profile_stars = transverse_profile(dstar, o.profile_half_range_deg, o.profile_bin_deg);
    a.profile_dm = transverse_profile(ddm, o.profile_half_range_deg, o.profile_bin_deg);
    a.counts = counts_along_stream(phi1, dstar, o.counts_bin_deg, o.counts_band_deg);
  }
  if (o.keep_coordinates) {
    a.lz.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) a.lz[i] = angular_momentum_z(p.pos[i], p.vel[i]);
    a.coords = std::move(coords);
  }
  return a;
}

}  // namespace gcstream::analysis
