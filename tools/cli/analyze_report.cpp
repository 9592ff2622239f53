#include "cli/analyze_report.h"
#include "cli/commands.h"
#include "cli/json_output.h"

#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "analysis/linalg_clblast.h"
#include "analysis/run_host.h"
#include "analysis/stream_analysis.h"
#include "analysis/time_series.h"
#include "cl/runtime.h"
#include "io/run_directory.h"

namespace gcstream::cli {
namespace {

using nlohmann::json;
using namespace analysis;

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

json snapshot_json(const std::string& file, const StreamAnalysis& a, const AnalyzeOptions& o) {
  json j{{"file", file}, {"time_gyr", a.time_gyr}, {"species", species_name(a.species)},
         {"n_particles", a.n_particles}, {"n_species", a.n_species}, {"n_stream", a.n_stream},
         {"status", a.enough_stream_stars ? "ok" : "too_few_stream_stars"}, {"message", a.message},
         {"gc_remnant", clump_json(a.remnants.gc, a.gc_stream_coords)},
         {"subhalo_remnant", clump_json(a.remnants.subhalo, {})},
         {"micro_galaxy", clump_json(a.remnants.micro_galaxy, a.micro_galaxy_stream_coords)},
         {"frame", {{"rotation", a.frame.rotation}, {"pole", vec(a.frame.pole())}, {"origin", vec(a.frame.origin())}}}};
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

json points_json(const std::string& file, const io::Snapshot& snap, const StreamAnalysis& a) {
  json stars{{"phi1", json::array()}, {"phi2", json::array()}, {"lz", json::array()}, {"masked", json::array()}};
  json dm{{"phi1", json::array()}, {"phi2", json::array()}};
  std::size_t n_dm = 0;
  for (auto c : snap.components) n_dm += c == io::Component::dark_matter;
  const std::size_t stride = std::max<std::size_t>(1, n_dm / 50000);  // keep the file small
  std::size_t k_dm = 0;
  auto r4 = [](double x) { return std::round(x * 1e4) / 1e4; };
  for (std::size_t i = 0; i < snap.particles.size(); ++i) {
    if (snap.components[i] == io::Component::cluster) {
      stars["phi1"].push_back(r4(a.coords.phi1_deg[i]));
      stars["phi2"].push_back(r4(a.coords.phi2_deg[i]));
      stars["lz"].push_back(std::round(a.lz[i] * 10) / 10);
      stars["masked"].push_back(int(a.remnants.masked[i]));
    } else if (snap.components[i] == io::Component::dark_matter && k_dm++ % stride == 0) {
      dm["phi1"].push_back(r4(a.coords.phi1_deg[i]));
      dm["phi2"].push_back(r4(a.coords.phi2_deg[i]));
    }
  }
  return {{"file", file}, {"time_gyr", a.time_gyr}, {"stars", stars}, {"dm", dm}, {"dm_stride", stride},
          {"gc_remnant", clump_json(a.remnants.gc, a.gc_stream_coords)},
          {"micro_galaxy", clump_json(a.remnants.micro_galaxy, a.micro_galaxy_stream_coords)},
          {"status", a.enough_stream_stars ? "ok" : "too_few_stream_stars"}};
}

// "w 41 pc + cocoon 290 pc (f 0.25)", "one component, w 40 pc" or "".
std::string components_line(const Decomposition& d) {
  char s[96] = "";
  if (d.n_components == 2)
    std::snprintf(s, sizeof s, "%.1f pc + cocoon %.1f pc (f %.3f)", d.narrow.width, d.cocoon.width, d.cocoon.fraction);
  else if (d.n_components == 1)
    std::snprintf(s, sizeof s, "one component, %.1f pc", d.narrow.width);
  return s;
}

void print_snapshot(std::FILE* out, const std::string& file, const StreamAnalysis& a) {
  std::fprintf(out, "%s  t = %.3f Gyr  %s: %zu, outside the remnant masks %zu (%.1f%%)\n",
               std::filesystem::path(file).filename().c_str(), a.time_gyr, species_name(a.species), a.n_species,
               a.n_stream, 100.0 * a.n_stream / std::max<std::size_t>(1, a.n_species));
  if (const auto& g = a.remnants.gc)
    std::fprintf(out, "  GC remnant: %zu stars bound (%.3g Msun), r_half %.3f kpc, r_J %.3f kpc, at phi1 = 0\n",
                 g->bound_count, g->bound_mass, g->half_mass_radius, g->jacobi_radius);
  else
    std::fprintf(out, "  GC remnant: none (dissolved); phi1 = 0 at the stream median\n");
  if (const auto& s = a.remnants.subhalo)
    std::fprintf(out, "  subhalo remnant: %.3g Msun bound (%zu particles), r_J %.2f kpc\n", s->bound_mass,
                 s->bound_count, s->jacobi_radius);
  if (const auto& m = a.remnants.micro_galaxy)
    std::fprintf(out, "  micro-galaxy: %zu stars (%.3g Msun) at phi1 = %.2f deg, phi2 = %.2f deg, masked within %.2f kpc\n",
                 m->bound_count, m->bound_mass, a.micro_galaxy_stream_coords.x, a.micro_galaxy_stream_coords.y,
                 m->mask_radius);
  if (!a.enough_stream_stars) {
    std::fprintf(out, "  %s\n", a.message.c_str());
    return;
  }
  if (a.wraps.n_other > 0)
    std::fprintf(out, "  %zu stars of another wrap left out (|d - D(phi1)| > %.2f kpc)\n", a.wraps.n_other,
                 a.wraps.window_kpc);
  if (!a.statistics.empty())
    std::fprintf(out, "  dispersions: %s\n", a.statistics.front().definition == "plain"
                                                 ? "plain (every stream star, the paper's definition)"
                                                 : a.statistics.front().definition.c_str());
  std::fprintf(out, "  %-12s %6s %18s %24s %20s   %s\n", "segments", "n_seg", "w [pc]", "sigma_Lz [kpc km/s]",
               "sigma_vlos [km/s]", "narrow + cocoon (stacked profile)");
  for (const auto& st : a.statistics) {
    if (!st.valid()) {
      std::fprintf(out, "  %-12s %6zu  too few stars per segment\n", st.segmentation.c_str(), st.segments.size());
      continue;
    }
    std::fprintf(out, "  %-12s %6zu %9.1f +- %6.1f %14.2f +- %7.2f %11.3f +- %6.3f   %s\n", st.segmentation.c_str(),
                 st.segments.size(), st.w_pc.value, st.w_pc.err, st.sigma_lz.value, st.sigma_lz.err,
                 st.sigma_vlos.value, st.sigma_vlos.err, components_line(st.stacked).c_str());
  }
}

// "+4.2 %/Gyr", or "n/a" without a fit.
std::string percent(double x) {
  if (!std::isfinite(x)) return "n/a";
  char s[32];
  std::snprintf(s, sizeof s, "%+.1f %%/Gyr", x);
  return s;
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

}  // namespace

void add_analyze_options(CLI::App* sub, AnalyzeOptions& o) {
  sub->add_option("--species", o.species, "Particles measured: stars (GC, PartType4), dm (PartType1) or all")
      ->check(CLI::IsMember({"stars", "dm", "all"}));
  auto* deg = sub->add_option("--segment-deg", o.segment_deg,
                               "Segment lengths along phi1 in degrees, comma-separated; each gets its own statistics "
                               "(default 5)")
                   ->delimiter(',')
                   ->check(CLI::PositiveNumber);
  sub->add_option("--segment-kpc", o.segment_kpc,
                  "Segment lengths in kpc along the stream (path along the track, from the remnant), "
                  "comma-separated, instead of degrees")
      ->delimiter(',')
      ->check(CLI::PositiveNumber)
      ->excludes(deg);
  sub->add_option("--stars-per-segment", o.stars_per_segment, "Segments of this many stars instead of degrees");
  sub->add_option("--clip", o.clip_sigma,
                  "Clip each segment's outliers iteratively at SIGMA (the earlier estimator, e.g. 4); default 0: the "
                  "paper's plain dispersion")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--wrap-window", o.wrap_window_sigma,
                  "Leave out stars of another wrap: |distance - distance track| beyond this many depth sigmas "
                  "(default 10; 0 keeps every star)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--min-stars-per-segment", o.min_stars_per_segment, "Sparser segments are skipped (default 20)");
  sub->add_option("--min-stream-stars", o.min_stream_stars,
                  "Fewer stars outside the remnant masks: no statistics (default 100)");
  sub->add_option("--track-degree", o.track_degree, "Degree of the phi2(phi1) track polynomial (default 3)")
      ->check(CLI::Range(0, 9));
  sub->add_option("--mask-radius", o.mask_radius_kpc, "Radius masked around the GC remnant, kpc (default 0.2)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--observer", o.observer, "schoenrich2010 (default: R0 = 8 kpc, v_c(R0) + 12.24) or astropy-v4")
      ->check(CLI::IsMember({"schoenrich2010", "astropy-v4"}));
  sub->add_option("--from-gyr", o.from_gyr, "Time series: fit only snapshots from this time on (Gyr)");
  sub->add_option("--linalg", o.linalg, "cpu (default) or clblast: frame rotations and fits on an OpenCL device")
      ->check(CLI::IsMember({"cpu", "clblast"}));
  sub->add_option("--device", o.device, "OpenCL device for --linalg clblast (index or name)");
  add_units_option(sub, o.units);
}

AnalyzeOutput run_analysis(const AnalyzeOptions& o, std::FILE* out) {
  namespace fs = std::filesystem;
  AnalyzeOutput result;
  std::error_code ec;
  if (!fs::exists(o.input, ec)) throw std::runtime_error(o.input + ": no such file or directory");
  result.is_run_dir = fs::is_directory(o.input, ec);
  const std::vector<std::string> files =
      result.is_run_dir ? io::RunDirectory(o.input).snapshots() : std::vector<std::string>{o.input};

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

  result.report = {{"input", o.input},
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
    const io::Snapshot snap = io::read_snapshot(files[k], o.units);
    StreamAnalysis a;
    try {
      // The run's own galaxy (its used parameters). Without one (Appendix A's isolated
      // subhalos) there is no tidal field: no Jacobi-radius cut, only energetically
      // bound within the search radius.
      const potential::PotentialPtr host = run_host.host(snap);
      ao.remnant.circular_speed = host ? std::function<double(double)>([host](double R) { return host->circular_speed(R); })
                                       : std::function<double(double)>([](double) { return 0.0; });
      ao.observer = observer_by_name(o.observer, run_host.circular_speed_at_sun(snap));
      a = analyze_snapshot(snap, ao, *linalg);
    } catch (const std::exception& e) {
      throw std::runtime_error(files[k] + ": " + e.what());
    }
    print_snapshot(out, files[k], a);
    result.report["snapshots"].push_back(snapshot_json(files[k], a, o));
    times.push_back(a.time_gyr);
    const auto labels = segmentation_labels(ao.statistics);
    per_length.resize(labels.size());
    for (std::size_t s = 0; s < labels.size(); ++s) {
      StreamStatistics st;
      if (s < a.statistics.size() && a.enough_stream_stars) st = a.statistics[s];
      st.segmentation = labels[s];
      per_length[s].push_back(st);
    }
    if (last) result.points = points_json(files[k], snap, a);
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
      std::fprintf(out, "time series (%s, %zu snapshots with statistics from %.2f Gyr on): w %s, sigma_Lz %s, sigma_vlos %s\n",
                   j["segmentation"].get<std::string>().c_str(), ts.w_fit.n, o.from_gyr,
                   percent(ts.w_fit.percent_per_gyr).c_str(), percent(ts.sigma_lz_fit.percent_per_gyr).c_str(),
                   percent(ts.sigma_vlos_fit.percent_per_gyr).c_str());
    }
  }
  return result;
}

}  // namespace gcstream::cli
