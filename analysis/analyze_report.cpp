#include "analysis/analyze_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "analysis/icrs.h"
#include "analysis/linalg_clblast.h"
#include "analysis/report_json.h"
#include "analysis/run_host.h"
#include "analysis/time_series.h"
#include "cl/runtime.h"
#include "io/run_directory.h"

namespace gcstream::analysis {
namespace {

using nlohmann::json;

json vec(const Vec3& v) { return json::array({v.x, v.y, v.z}); }

json histogram_json(const Histogram& h) {
  return {{"edges_deg", h.edges}, {"counts", h.counts}, {"errors", h.errors}, {"total", h.total}};
}

json clump_json(const std::optional<Clump>& c, const Vec3& sky) {
  if (!c) return nullptr;
  return {{"centre_kpc", vec(c->centre)}, {"velocity_kms", vec(c->velocity)}, {"bound_mass_msun", c->bound_mass},
          {"bound_count", c->bound_count}, {"half_mass_radius_kpc", c->half_mass_radius},
          {"jacobi_radius_kpc", c->jacobi_radius}, {"mask_radius_kpc", c->mask_radius},
          {"phi1_deg", sky.x}, {"phi2_deg", sky.y}, {"distance_kpc", sky.z}};
}

// The narrow component and the cocoon (analysis/decomposition.h); with one component
// w_cocoon_pc is null and f_cocoon 0, and "fit" keeps the rejected two-Gaussian fit.
json decomposition_json(const Decomposition& d) {
  if (!d.valid()) return {{"n", d.n}, {"n_components", 0}};
  return {{"n", d.n}, {"n_used", d.n_used}, {"n_components", d.n_components},
          {"definition", "two-Gaussian maximum likelihood, BIC"},
          {"w_narrow_pc", finite_or_null(d.narrow.width)}, {"w_cocoon_pc", finite_or_null(d.cocoon.width)}, {"f_cocoon", d.cocoon.fraction},
          {"sigma_lz_narrow", finite_or_null(d.narrow.sigma_lz)}, {"sigma_lz_cocoon", finite_or_null(d.cocoon.sigma_lz)},
          {"sigma_vlos_narrow", finite_or_null(d.narrow.sigma_vlos)}, {"sigma_vlos_cocoon", finite_or_null(d.cocoon.sigma_vlos)},
          {"delta_bic", finite_or_null(d.delta_bic)}, {"ln_l_single", finite_or_null(d.ln_l_single)}, {"ln_l_double", finite_or_null(d.ln_l_double)},
          {"fit", {{"w_narrow_pc", finite_or_null(d.fit_narrow_width)}, {"w_cocoon_pc", finite_or_null(d.fit_cocoon_width)},
                   {"f_cocoon", finite_or_null(d.fit_cocoon_fraction)}}}};
}

json statistics_json(const StreamStatistics& st) {
  json segments = json::array();
  for (const auto& s : st.segments) {
    json seg{{"phi1_lo_deg", s.phi1_lo}, {"phi1_hi_deg", s.phi1_hi}, {"n", s.n},
             {"distance_kpc", s.distance_kpc}, {"w_pc", finite_or_null(s.w_pc)}, {"sigma_lz", finite_or_null(s.sigma_lz)},
             {"sigma_vlos", finite_or_null(s.sigma_vlos)}, {"decomposition", decomposition_json(s.profile)}};
    if (st.segment_kpc > 0) seg["along_lo_kpc"] = s.along_lo_kpc, seg["along_hi_kpc"] = s.along_hi_kpc;
    segments.push_back(seg);
  }
  const Decomposition& d = st.stacked;
  return {{"segmentation", st.segmentation}, {"definition", st.definition}, {"segment_deg", st.segment_deg},
          {"segment_kpc", st.segment_kpc}, {"stars_per_segment", st.stars_per_segment},
          {"n_segments", st.segments.size()},
          {"w_pc", finite_or_null(st.w_pc.value)}, {"w_pc_err", finite_or_null(st.w_pc.err)},
          {"sigma_lz", finite_or_null(st.sigma_lz.value)}, {"sigma_lz_err", finite_or_null(st.sigma_lz.err)},
          {"sigma_vlos", finite_or_null(st.sigma_vlos.value)}, {"sigma_vlos_err", finite_or_null(st.sigma_vlos.err)},
          {"w_narrow_pc", d.valid() ? finite_or_null(d.narrow.width) : json(nullptr)},
          {"w_cocoon_pc", d.valid() ? finite_or_null(d.cocoon.width) : json(nullptr)},
          {"f_cocoon", d.valid() ? json(d.cocoon.fraction) : json(nullptr)},
          {"decomposition", decomposition_json(d)}, {"n_segments_fitted", st.n_segments_fitted},
          {"n_segments_two_components", st.n_segments_two_components}, {"segments", segments}};
}

json wraps_json(const WrapSelection& w, double window_sigma) {
  return {{"applied", w.applied}, {"window_sigma", window_sigma}, {"excluded", w.n_other},
          {"depth_sigma_kpc", w.depth_sigma_kpc}, {"window_kpc", w.window_kpc},
          {"distance_track", {{"coefficients", w.distance_track.coefficients}, {"centre_deg", w.distance_track.centre},
                              {"scale_deg", w.distance_track.scale}}}};
}

json sky_direction_json(const SkyDirection& s) {
  return {{"ra_deg", s.ra_deg}, {"dec_deg", s.dec_deg}, {"xyz", vec(s.xyz)}};
}

// The stream frame in ICRS, for tools that work on the sky (gala's GreatCircleICRSFrame):
// its pole and phi1 = 0 direction, and the rotation's rows in ICRS axes.
json frame_icrs_json(const StreamFrame& frame, const IcrsFrame& icrs) {
  json rows = json::array();
  for (int k = 0; k < 3; ++k) {
    const Vec3 row = icrs.to_icrs_axes({frame.rotation[3 * k], frame.rotation[3 * k + 1], frame.rotation[3 * k + 2]});
    rows.insert(rows.end(), {row.x, row.y, row.z});
  }
  return {{"pole", sky_direction_json(direction_to_icrs(icrs, frame.pole()))},
          {"origin", sky_direction_json(direction_to_icrs(icrs, frame.origin()))}, {"rotation", rows}};
}

json snapshot_json(const std::string& file, const StreamAnalysis& a, const AnalyzeOptions& o, const IcrsFrame& icrs) {
  json j{{"file", file}, {"time_gyr", a.time_gyr}, {"species", species_name(a.species)},
         {"n_particles", a.n_particles}, {"n_species", a.n_species}, {"n_stream", a.n_stream},
         {"status", a.enough_stream_stars ? "ok" : "too_few_stream_stars"}, {"message", a.message},
         {"gc_remnant", clump_json(a.remnants.gc, a.gc_stream_coords)},
         {"subhalo_remnant", clump_json(a.remnants.subhalo, {})},
         {"micro_galaxy", clump_json(a.remnants.micro_galaxy, a.micro_galaxy_stream_coords)},
         {"frame", {{"rotation", a.frame.rotation}, {"pole", vec(a.frame.pole())}, {"origin", vec(a.frame.origin())},
                    {"icrs", frame_icrs_json(a.frame, icrs)}}}};
  if (a.has_track)
    j["track"] = {{"degree", o.track_degree}, {"coefficients", a.track.coefficients}, {"centre_deg", a.track.centre},
                  {"scale_deg", a.track.scale}, {"phi1_min_deg", a.track.phi1_min},
                  {"phi1_max_deg", a.track.phi1_max}, {"scatter_deg", a.track.scatter_deg},
                  {"n_used", a.track.n_used}};
  // The headline keys are those of the first segmentation; all of them are in "statistics".
  const StreamStatistics none;
  const auto& first = a.statistics.empty() ? none : a.statistics.front();
  const json headline = statistics_json(first);
  for (const char* key : {"w_pc", "w_pc_err", "sigma_lz", "sigma_lz_err", "sigma_vlos", "sigma_vlos_err", "w_narrow_pc",
                          "w_cocoon_pc", "f_cocoon"})
    j[key] = a.enough_stream_stars ? headline[key] : json(nullptr);
  j["definition"] = statistic_definition(o.clip_sigma);
  if (a.enough_stream_stars) j["other_wrap"] = wraps_json(a.wraps, o.wrap_window_sigma);
  j["statistics"] = json::array();
  for (const auto& st : a.statistics) j["statistics"].push_back(statistics_json(st));
  j["profiles"] = {{"stars", histogram_json(a.profile_stars)}, {"dm", histogram_json(a.profile_dm)},
                   {"counts_along_phi1", histogram_json(a.counts)}};
  return j;
}

json points_json(const std::string& file, const io::Snapshot& snap, const StreamAnalysis& a, const IcrsFrame& icrs) {
  json stars{{"phi1", json::array()}, {"phi2", json::array()}, {"lz", json::array()}, {"masked", json::array()}};
  // The stars as astropy's ICRS sees them, rounded far below any survey's errors to keep
  // the file small: 1e-6 deg (3.6 mas), 1e-5 kpc (0.01 pc), 1e-4 mas/yr, 1 m/s.
  json ra = json::array(), dec = json::array(), distance = json::array(), pm_ra = json::array(), pm_dec = json::array(),
       v_los = json::array();
  json dm{{"phi1", json::array()}, {"phi2", json::array()}};
  std::size_t n_dm = 0;
  for (auto c : snap.components) n_dm += c == io::Component::dark_matter;
  const std::size_t stride = std::max<std::size_t>(1, n_dm / 50000);  // keep the file small
  std::size_t k_dm = 0;
  // x to 1 / per_unit: divided (not multiplied by 1e-n) so the result is the double
  // nearest the decimal, which prints short.
  auto rounded = [](double x, double per_unit) { return std::round(x * per_unit) / per_unit; };
  auto r4 = [&](double x) { return rounded(x, 1e4); };
  for (std::size_t i = 0; i < snap.particles.size(); ++i) {
    if (snap.components[i] == io::Component::cluster) {
      stars["phi1"].push_back(r4(a.coords.phi1_deg[i]));
      stars["phi2"].push_back(r4(a.coords.phi2_deg[i]));
      stars["lz"].push_back(rounded(a.lz[i], 10));
      stars["masked"].push_back(int(a.remnants.masked[i]));
      const IcrsAstrometry sky = to_icrs(icrs, snap.particles.pos[i], snap.particles.vel[i]);
      ra.push_back(rounded(sky.ra_deg, 1e6));
      dec.push_back(rounded(sky.dec_deg, 1e6));
      distance.push_back(rounded(sky.distance_kpc, 1e5));
      pm_ra.push_back(r4(sky.pm_ra_cosdec_mas_yr));
      pm_dec.push_back(r4(sky.pm_dec_mas_yr));
      v_los.push_back(rounded(sky.radial_velocity_kms, 1e3));
    } else if (snap.components[i] == io::Component::dark_matter && k_dm++ % stride == 0) {
      dm["phi1"].push_back(r4(a.coords.phi1_deg[i]));
      dm["phi2"].push_back(r4(a.coords.phi2_deg[i]));
    }
  }
  stars["ra_deg"] = ra, stars["dec_deg"] = dec, stars["distance_kpc"] = distance;
  stars["pm_ra_cosdec_mas_yr"] = pm_ra, stars["pm_dec_mas_yr"] = pm_dec, stars["v_los_kms"] = v_los;
  return {{"file", file}, {"time_gyr", a.time_gyr}, {"stars", stars}, {"dm", dm}, {"dm_stride", stride},
          {"gc_remnant", clump_json(a.remnants.gc, a.gc_stream_coords)},
          {"micro_galaxy", clump_json(a.remnants.micro_galaxy, a.micro_galaxy_stream_coords)},
          {"status", a.enough_stream_stars ? "ok" : "too_few_stream_stars"}};
}

json fit_json(const LinearFit& f) {
  return {{"slope_per_gyr", finite_or_null(f.slope)}, {"slope_err", finite_or_null(f.slope_err)}, {"intercept", finite_or_null(f.intercept)},
          {"mean", finite_or_null(f.mean)}, {"percent_per_gyr", finite_or_null(f.percent_per_gyr)}, {"n", f.n}};
}

std::unique_ptr<Linalg> make_linalg(const AnalyzeOptions& o, std::shared_ptr<cl::Runtime>& rt) {
  if (o.linalg == "cpu") return std::make_unique<CpuLinalg>();
  if (o.linalg != "clblast") throw std::runtime_error("--linalg must be cpu or clblast, not '" + o.linalg + "'");
  rt = cl::Runtime::open(o.device);
  return std::make_unique<ClblastLinalg>(rt->context(), rt->queue(), rt->info().fp64);
}

// The snapshots named files[k], each given by load(k), into the report of `input`.
AnalyzeOutput report_of(const std::string& input, const std::vector<std::string>& files, bool run_dir,
                        const std::function<io::Snapshot(std::size_t)>& load, const AnalyzeOptions& o,
                        const SnapshotObserver& each) {
  AnalyzeOutput result;
  result.is_run_dir = run_dir;
  AnalysisOptions ao;
  ao.species = parse_species(o.species);
  ao.remnant.gc_mask_radius_kpc = o.mask_radius_kpc;
  ao.track.degree = o.track_degree;
  ao.statistics.segment_deg = o.segment_deg;
  ao.statistics.segment_kpc = o.segment_kpc;
  ao.statistics.stars_per_segment = o.stars_per_segment;
  ao.statistics.clip_sigma = o.clip_sigma;
  ao.wraps.window_sigma = o.wrap_window_sigma;
  ao.statistics.min_stars_per_segment = o.min_stars_per_segment;
  ao.min_stream_stars = o.min_stream_stars;
  std::shared_ptr<cl::Runtime> rt;
  const auto linalg = make_linalg(o, rt);

  result.report = {{"input", input},
                   {"options", {{"species", o.species}, {"segment_deg", o.segment_deg},
                                {"segment_kpc", o.segment_kpc}, {"stars_per_segment", o.stars_per_segment},
                                {"definition", statistic_definition(o.clip_sigma)}, {"clip_sigma", o.clip_sigma},
                                {"wrap_window_sigma", o.wrap_window_sigma},
                                {"min_stars_per_segment", o.min_stars_per_segment},
                                {"min_stream_stars", o.min_stream_stars}, {"track_degree", o.track_degree},
                                {"mask_radius_kpc", o.mask_radius_kpc}, {"linalg", linalg->name()}}},
                   {"snapshots", json::array()}};
  std::vector<double> times;
  std::vector<std::vector<StreamStatistics>> per_length;
  RunHostGalaxy run_host;
  for (std::size_t k = 0; k < files.size(); ++k) {
    const bool last = k + 1 == files.size();
    ao.keep_coordinates = last;
    const io::Snapshot snap = load(k);
    StreamAnalysis a;
    IcrsFrame icrs;
    try {
      // The run's own galaxy (its used parameters). Without one (Appendix A's isolated
      // subhalos) there is no tidal field: no Jacobi-radius cut, only energetically
      // bound within the search radius.
      const potential::PotentialPtr host = run_host.host(snap);
      ao.remnant.circular_speed = host ? std::function<double(double)>([host](double R) { return host->circular_speed(R); })
                                       : std::function<double(double)>([](double) { return 0.0; });
      ao.observer = observer_by_name(o.observer, run_host.circular_speed_at_sun(snap));
      icrs = icrs_frame(ao.observer);
      a = analyze_snapshot(snap, ao, *linalg);
    } catch (const std::exception& e) {
      throw std::runtime_error(files[k] + ": " + e.what());
    }
    if (each) each(files[k], a);
    result.report["snapshots"].push_back(snapshot_json(files[k], a, o, icrs));
    times.push_back(a.time_gyr);
    const auto labels = segmentation_labels(ao.statistics);
    per_length.resize(labels.size());
    for (std::size_t s = 0; s < labels.size(); ++s) {
      StreamStatistics st;
      if (s < a.statistics.size() && a.enough_stream_stars) st = a.statistics[s];
      st.segmentation = labels[s];
      per_length[s].push_back(st);
    }
    if (last) result.points = points_json(files[k], snap, a, icrs);
  }
  // The last snapshot's Sun (a run's snapshots share one galaxy).
  result.report["observer"] = {{"name", ao.observer.name}, {"position_kpc", vec(ao.observer.position)},
                               {"velocity_kms", vec(ao.observer.velocity)}};
  if (result.is_run_dir) {
    result.report["time_series"] = json::array();
    for (const auto& stats : per_length) {
      const TimeSeries ts = time_series(times, stats, o.from_gyr);
      json j{{"segmentation", stats.empty() ? "" : stats.front().segmentation},
             {"definition", statistic_definition(o.clip_sigma)},
             {"from_gyr", o.from_gyr}, {"time_gyr", ts.time_gyr}};
      for (const auto& [key, series] : {std::pair{"w_pc", &ts.w_pc}, std::pair{"sigma_lz", &ts.sigma_lz},
                                        std::pair{"sigma_vlos", &ts.sigma_vlos}}) {
        json v = json::array(), e = json::array();
        for (const auto& est : *series) v.push_back(finite_or_null(est.value)), e.push_back(finite_or_null(est.err));
        j[key] = v;
        j[std::string(key) + "_err"] = e;
      }
      j["fit"] = {{"w_pc", fit_json(ts.w_fit)}, {"sigma_lz", fit_json(ts.sigma_lz_fit)},
                  {"sigma_vlos", fit_json(ts.sigma_vlos_fit)}};
      result.report["time_series"].push_back(j);
    }
  }
  return result;
}

}  // namespace

AnalyzeOutput analyze_report(const AnalyzeOptions& o, const SnapshotObserver& each) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(o.input, ec)) throw std::runtime_error(o.input + ": no such file or directory");
  const bool run_dir = fs::is_directory(o.input, ec);
  const std::vector<std::string> files = run_dir ? io::RunDirectory(o.input).snapshots() : std::vector<std::string>{o.input};
  return report_of(o.input, files, run_dir, [&](std::size_t k) { return io::read_snapshot(files[k], o.units); }, o, each);
}

AnalyzeOutput analyze_report(const io::Snapshot& snapshot, const std::string& label, const AnalyzeOptions& o,
                             const SnapshotObserver& each) {
  return report_of(label, {label}, false, [&](std::size_t) { return snapshot; }, o, each);
}

}  // namespace gcstream::analysis
