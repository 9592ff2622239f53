#include "analysis/suite_results.h"

#include <filesystem>
#include <fstream>

#include "analysis/analyze_report.h"
#include "analysis/population_table.h"
#include "analysis/report_json.h"
#include "analysis/run_history.h"
#include "io/atomic_file.h"
#include "io/run_directory.h"
#include "io/snapshot.h"
#include "suite/manifest.h"
#include "suite/run_completion.h"
#include "suite/run_state.h"

namespace gcstream::analysis {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json cache_key(const std::string& snapshot, const AnalyzeOptions& a) {
  std::error_code ec;
  const auto mtime = fs::last_write_time(snapshot, ec).time_since_epoch().count();
  return {{"snapshot", fs::path(snapshot).filename().string()}, {"size", fs::file_size(snapshot, ec)},
          {"mtime", static_cast<long long>(mtime)}, {"segment_deg", a.segment_deg}};
}

// The run's end and its subhalo's life from diagnostics.csv (read afresh: it is small);
// the error when it gives none.
std::string add_history(json& rec, const std::string& run_dir) {
  try {
    const RunHistory h = read_run_history(io::RunDirectory(run_dir).diagnostics());
    rec["r_com_kpc"] = finite_or_null(h.r_com_kpc);
    rec["subhalo_mass_3kpc_msun"] = finite_or_null(h.subhalo_mass_3kpc_msun);
    rec["subhalo_disruption_gyr"] = finite_or_null(h.subhalo_disruption_gyr);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

double bound_mass(const json& clump) { return clump.is_object() ? clump.value("bound_mass_msun", 0.0) : 0.0; }

// One run's record from gcstream analyze's report of its final snapshot.
json measure(const std::string& snapshot, const AnalyzeOptions& a) {
  const AnalyzeOutput out = analyze_report(a);
  const json& s = out.report["snapshots"].at(0);
  const io::Snapshot snap = io::read_snapshot(snapshot);
  double dm = 0;
  for (std::size_t i = 0; i < snap.particles.size(); ++i)
    if (snap.components[i] == io::Component::dark_matter) dm += snap.particles.mass[i];
  const double n_stars = s.value("n_species", 0.0);
  const json& gc = s["gc_remnant"];
  json rec{{"snapshot", snapshot}, {"time_gyr", s["time_gyr"]}, {"n_stream", s["n_stream"]}, {"status", s["status"]},
           {"f_gc", gc.is_object() && n_stars > 0 ? gc.value("bound_count", 0.0) / n_stars : 0.0},
           {"subhalo_bound_fraction", dm > 0 ? json(bound_mass(s["subhalo_remnant"]) / dm) : json(nullptr)},
           {"remnant_mass_msun", bound_mass(gc)}, {"micro_galaxy_mass_msun", bound_mass(s["micro_galaxy"])},
           {"statistics", json::array()}};
  if (s["status"] != "ok") rec["reason"] = s["message"];
  for (std::size_t k = 0; k < a.segment_deg.size(); ++k) {
    json st = json::object();
    if (s["status"] == "ok" && k < s["statistics"].size()) {
      const json& x = s["statistics"][k];
      for (const char* key : {"w_pc", "w_pc_err", "sigma_lz", "sigma_lz_err", "sigma_vlos", "sigma_vlos_err"}) st[key] = x[key];
    }
    st["segment_deg"] = a.segment_deg[k];
    rec["statistics"].push_back(st);
  }
  return rec;
}

}  // namespace

Collection collect_runs(const std::string& dir, const std::vector<double>& segment_deg,
                        const std::function<void(const CollectedRun&)>& each) {
  const auto manifest = suite::read_manifest(dir);
  Collection c;
  c.dir = dir;
  c.segment_deg = segment_deg;
  c.grid_keys = manifest.value("grid_keys", std::vector<std::string>{});
  AnalyzeOptions a;
  a.segment_deg = segment_deg;
  for (const auto& r : manifest["runs"]) {
    const std::string name = r.at("name"), rd = suite::run_directory(dir, r);
    const auto state = suite::read_run_state(rd);
    json rec{{"name", name}, {"state", state.state}};
    for (const char* k : {"model", "r_p", "v_t", "L0_over_Lcirc"})
      if (r.contains(k)) rec[k] = r[k];
    // A GC without a subhalo is an in-situ one: its group in population and classify.
    if (!r.contains("model")) rec["model"] = "in_situ";
    rec["parameters"] = r["parameters"];
    if (state.state != "done") {
      rec["reason"] = "not finished (" + state.state + ")";
      c.results.push_back(rec);
      c.unfinished.push_back(name);
      if (each) each({c.results.back(), CollectedRun::Outcome::unfinished, ""});
      continue;
    }
    const suite::RunCompletion completion = suite::verify_completion(rd);
    if (!completion.complete) {
      rec["state"] = "incomplete";
      rec["reason"] = "said done, but " + completion.reason;
      c.results.push_back(rec);
      c.unfinished.push_back(name);
      if (each) each({c.results.back(), CollectedRun::Outcome::incomplete, completion.reason});
      continue;
    }
    const std::string snapshot = completion.last_snapshot;
    a.input = snapshot;
    const json key = cache_key(snapshot, a);
    const std::string cache_path = rd + "/analysis.json";
    json m;
    if (std::ifstream in(cache_path); in) {
      try {
        const json cached = json::parse(in);
        if (cached.value("key", json()) == key) m = cached["result"], ++c.cached;
      } catch (const json::exception&) {
        // a damaged cache is measured again
      }
    }
    if (m.is_null()) {
      m = measure(snapshot, a);
      io::write_text_file(cache_path, json{{"key", key}, {"result", m}}.dump(1) + "\n");
      ++c.analyzed;
    }
    rec.update(m);
    const std::string history_error = add_history(rec, rd);
    c.streams += m["status"] == "ok";
    c.results.push_back(rec);
    if (each) each({c.results.back(), CollectedRun::Outcome::measured, history_error});
  }
  return c;
}

void write_results_table(Collection& c) {
  const fs::path csv = fs::path(c.dir) / "results.csv";
  io::write_text_file(csv.string(), results_csv(c.results, c.segment_deg, c.grid_keys));
  io::write_text_file((fs::path(c.dir) / "results.json").string(), c.results.dump(2) + "\n");
  c.seeds = results_seed_scatter(read_csv(csv.string()), c.segment_deg);
}

void write_seed_scatter(const Collection& c) {
  const fs::path seeds_path = fs::path(c.dir) / "seed_scatter.json";
  if (!c.seeds.points.empty()) io::write_text_file(seeds_path.string(), c.seeds.points.dump(2) + "\n");
  else fs::remove(seeds_path);  // (a suite re-planned without seeds)
}

Collection collect_suite(const std::string& dir, const std::vector<double>& segment_deg) {
  Collection c = collect_runs(dir, segment_deg);
  write_results_table(c);
  write_seed_scatter(c);
  return c;
}

}  // namespace gcstream::analysis
