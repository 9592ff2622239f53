#include "cli/analyze_report.h"
#include "cli/commands.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace gcstream::cli {
namespace {

using nlohmann::json;
using namespace analysis;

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
  AnalyzeOutput result =
      analyze_report(o, [out](const std::string& file, const StreamAnalysis& a) { print_snapshot(out, file, a); });
  if (result.is_run_dir)
    for (const json& j : result.report["time_series"]) {
      auto rate = [&](const char* key) {
        const json& p = j["fit"][key]["percent_per_gyr"];
        return percent(p.is_number() ? p.get<double>() : NAN);
      };
      std::fprintf(out, "time series (%s, %zu snapshots with statistics from %.2f Gyr on): w %s, sigma_Lz %s, sigma_vlos %s\n",
                   j["segmentation"].get<std::string>().c_str(), j["fit"]["w_pc"]["n"].get<std::size_t>(), o.from_gyr,
                   rate("w_pc").c_str(), rate("sigma_lz").c_str(), rate("sigma_vlos").c_str());
    }
  return result;
}

}  // namespace gcstream::cli
