// gcstream suite collect DIR: every finished run's final snapshot (verified: the last by
// number, at the t_end of the run's current configuration; suite/run_completion.h)
// through the code of
// `gcstream analyze` (cli/analyze_report), cached in RUN_DIR/analysis.json under the
// snapshot's size and time stamp and the options, into DIR/results.csv and
// DIR/results.json. Runs without a stream are listed with the reason. Grid points run
// with several seeds (Seed:value in the grid) get the mean and the scatter between
// seeds, printed and in DIR/seed_scatter.json. Each run's end (r_com) and its
// subhalo's life (mass within 3 kpc, disruption time) come from its diagnostics.csv.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/population_table.h"
#include "analysis/run_history.h"
#include "analysis/seed_scatter.h"
#include "io/run_directory.h"
#include "cli/analyze_report.h"
#include "cli/json_output.h"
#include "cli/seed_point_json.h"
#include "cli/suite_commands.h"
#include "io/snapshot.h"
#include "io/atomic_file.h"
#include "suite/manifest.h"
#include "suite/run_completion.h"
#include "suite/run_state.h"

namespace gcstream::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The column suffix of a segment length after the first: "_10deg".
std::string suffix(double deg) {
  std::ostringstream s;
  s << "_" << deg << "deg";
  return s.str();
}

json cache_key(const std::string& snapshot, const AnalyzeOptions& a) {
  std::error_code ec;
  const auto mtime = fs::last_write_time(snapshot, ec).time_since_epoch().count();
  return {{"snapshot", fs::path(snapshot).filename().string()}, {"size", fs::file_size(snapshot, ec)},
          {"mtime", static_cast<long long>(mtime)}, {"segment_deg", a.segment_deg}};
}

// The run's end and its subhalo's life from diagnostics.csv (read afresh: it is small).
void add_history(json& rec, const std::string& run_dir, std::FILE* out) {
  try {
    const analysis::RunHistory h = analysis::read_run_history(io::RunDirectory(run_dir).diagnostics());
    rec["r_com_kpc"] = finite_or_null(h.r_com_kpc);
    rec["subhalo_mass_3kpc_msun"] = finite_or_null(h.subhalo_mass_3kpc_msun);
    rec["subhalo_disruption_gyr"] = finite_or_null(h.subhalo_disruption_gyr);
  } catch (const std::exception& e) {
    std::fprintf(out, "%s: no history columns (%s)\n", rec["name"].get<std::string>().c_str(), e.what());
  }
}

double bound_mass(const json& clump) { return clump.is_object() ? clump.value("bound_mass_msun", 0.0) : 0.0; }

// One run's record from gcstream analyze's report of its final snapshot.
json measure(const std::string& snapshot, const AnalyzeOptions& a) {
  std::FILE* quiet = std::fopen("/dev/null", "w");
  AnalyzeOutput out;
  try {
    out = run_analysis(a, quiet);
  } catch (...) {
    std::fclose(quiet);
    throw;
  }
  std::fclose(quiet);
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

std::string csv_cell(const json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (s.find_first_of(",\"") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  }
  if (v.is_number_float()) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v.get<double>());
    return buf;
  }
  return v.dump();
}

// Per grid point with several finished seeds: mean and scatter of f_GC, the subhalo's
// bound fraction, the history columns and each segmentation's statistics, printed and
// as JSON.
json seed_scatter(const std::string& csv_path, const std::vector<double>& segment_deg, std::FILE* out) {
  const analysis::CsvTable t = analysis::read_csv(csv_path);
  json points = json::array();
  if (!analysis::has_seed_column(t)) return points;
  std::vector<std::pair<std::string, std::string>> columns{{"f_gc", ""},
                                                           {"subhalo_bound_fraction", ""},
                                                           {"r_com_kpc", ""},
                                                           {"subhalo_mass_3kpc_msun", ""},
                                                           {"subhalo_disruption_gyr", ""}};
  for (std::size_t k = 0; k < segment_deg.size(); ++k)
    for (const char* s : {"w_pc", "sigma_lz", "sigma_vlos"}) {
      const std::string col = std::string(s) + (k ? suffix(segment_deg[k]) : "");
      columns.push_back({col, analysis::error_column(t, col)});
    }
  for (const auto& [col, err] : columns)
    for (const auto& p : analysis::seed_points(t, col, err)) {
      auto it = std::find_if(points.begin(), points.end(), [&](const json& j) { return j["point"] == p.point; });
      if (it == points.end()) {
        points.push_back({{"point", p.point}, {"statistics", json::object()}});
        it = points.end() - 1;
      }
      (*it)["statistics"][col] = seed_point_json(p, false);
    }
  for (const auto& p : points) {
    std::fprintf(out, "between seeds, %s:\n", p["point"] == "" ? "every run (one grid point)" : p["point"].get<std::string>().c_str());
    for (const auto& c : columns) {
      if (!p["statistics"].contains(c.first)) continue;
      const json& st = p["statistics"][c.first];
      std::fprintf(out, "  %-24s %zu runs  mean %.4g +- %.3g  scatter %.3g\n", c.first.c_str(),
                   st["n"].get<std::size_t>(), st["mean"].get<double>(), st["mean_err"].get<double>(),
                   st["scatter"].get<double>());
    }
  }
  return points;
}

}  // namespace

int run_suite_collect(const SuiteCollectOptions& o) {
  const auto manifest = suite::read_manifest(o.dir);
  std::FILE* out = table_stream(o.json);
  AnalyzeOptions a;
  a.segment_deg = o.segment_deg;
  json results = json::array();
  std::vector<std::string> unfinished;  // not done, or said done without reaching t_end
  std::size_t analyzed = 0, cached = 0, streams = 0;
  for (const auto& r : manifest["runs"]) {
    const std::string name = r.at("name"), rd = suite::run_directory(o.dir, r);
    const auto state = suite::read_run_state(rd);
    json rec{{"name", name}, {"state", state.state}};
    for (const char* k : {"model", "r_p", "v_t", "L0_over_Lcirc"})
      if (r.contains(k)) rec[k] = r[k];
    // A GC without a subhalo is an in-situ one: its group in population and classify.
    if (!r.contains("model")) rec["model"] = "in_situ";
    rec["parameters"] = r["parameters"];
    if (state.state != "done") {
      rec["reason"] = "not finished (" + state.state + ")";
      results.push_back(rec);
      unfinished.push_back(name);
      std::fprintf(out, "%-24s %s\n", name.c_str(), rec["reason"].get<std::string>().c_str());
      continue;
    }
    const suite::RunCompletion completion = suite::verify_completion(rd);
    if (!completion.complete) {
      rec["state"] = "incomplete";
      rec["reason"] = "said done, but " + completion.reason;
      results.push_back(rec);
      unfinished.push_back(name);
      std::fprintf(out, "%-24s incomplete: %s\n", name.c_str(), completion.reason.c_str());
      continue;
    }
    const std::string snapshot = completion.last_snapshot;
    a.input = snapshot;
    const json key = cache_key(snapshot, a);
    const std::string cache_path = rd + "/analysis.json";
    json m;
    if (std::ifstream in(cache_path); in) {
      try {
        const json c = json::parse(in);
        if (c.value("key", json()) == key) m = c["result"], ++cached;
      } catch (const json::exception&) {
        // a damaged cache is measured again
      }
    }
    if (m.is_null()) {
      m = measure(snapshot, a);
      io::write_text_file(cache_path, json{{"key", key}, {"result", m}}.dump(1) + "\n");
      ++analyzed;
    }
    rec.update(m);
    add_history(rec, rd, out);
    streams += m["status"] == "ok";
    results.push_back(rec);
    const json& st = m["statistics"][0];
    if (m["status"] == "ok")
      std::fprintf(out, "%-24s f_GC %.3f  n_stream %5d  w %.1f +- %.1f pc  sigma_Lz %.2f +- %.2f  sigma_vlos %.3f +- %.3f\n",
                   name.c_str(), m["f_gc"].get<double>(), m["n_stream"].get<int>(), st.value("w_pc", NAN),
                   st.value("w_pc_err", NAN), st.value("sigma_lz", NAN), st.value("sigma_lz_err", NAN),
                   st.value("sigma_vlos", NAN), st.value("sigma_vlos_err", NAN));
    else
      std::fprintf(out, "%-24s no stream: %s\n", name.c_str(), m.value("reason", "").c_str());
  }

  // results.csv: the contract columns, then the others.
  std::vector<std::string> header{"name", "model", "r_p", "v_t", "f_gc", "n_stream"};
  const char* stats[] = {"w_pc", "w_pc_err", "sigma_lz", "sigma_lz_err", "sigma_vlos", "sigma_vlos_err"};
  for (std::size_t k = 0; k < o.segment_deg.size(); ++k)
    for (const char* s : stats) header.push_back(std::string(s) + (k ? suffix(o.segment_deg[k]) : ""));
  for (const char* s : {"L0_over_Lcirc", "state", "status", "reason", "time_gyr", "subhalo_bound_fraction",
                        "remnant_mass_msun", "micro_galaxy_mass_msun", "r_com_kpc", "subhalo_mass_3kpc_msun",
                        "subhalo_disruption_gyr"})
    header.push_back(s);
  const std::vector<std::string> grid_keys = manifest.value("grid_keys", std::vector<std::string>{});
  for (const auto& k : grid_keys) header.push_back(k);
  std::string csv;
  for (std::size_t i = 0; i < header.size(); ++i) csv += (i ? "," : "") + header[i];
  csv += "\n";
  for (const auto& rec : results) {
    std::vector<std::string> cells;
    for (const auto& col : header) {
      json v;
      bool found = false;
      for (std::size_t k = 0; k < o.segment_deg.size() && !found; ++k)
        for (const char* s : stats)
          if (col == std::string(s) + (k ? suffix(o.segment_deg[k]) : "")) {
            if (rec.contains("statistics") && rec["statistics"][k].contains(s)) v = rec["statistics"][k][s];
            found = true;
            break;
          }
      if (!found && rec.contains("parameters") && rec["parameters"].contains(col)) v = rec["parameters"][col], found = true;
      if (!found && rec.contains(col)) v = rec[col];
      cells.push_back(csv_cell(v));
    }
    for (std::size_t i = 0; i < cells.size(); ++i) csv += (i ? "," : "") + cells[i];
    csv += "\n";
  }
  io::write_text_file((fs::path(o.dir) / "results.csv").string(), csv);
  io::write_text_file((fs::path(o.dir) / "results.json").string(), json(results).dump(2) + "\n");
  const json seeds = seed_scatter((fs::path(o.dir) / "results.csv").string(), o.segment_deg, out);
  const fs::path seeds_path = fs::path(o.dir) / "seed_scatter.json";
  if (!seeds.empty()) io::write_text_file(seeds_path.string(), seeds.dump(2) + "\n");
  else fs::remove(seeds_path);  // (a suite re-planned without seeds)
  std::fprintf(out, "collected %zu finished runs of %zu (%zu with a stream; %zu analyzed, %zu from the cache) into %s/results.csv and results.json\n",
               results.size() - unfinished.size(), results.size(), streams, analyzed, cached, o.dir.c_str());
  if (!unfinished.empty()) {
    std::fprintf(out, "not collected (%zu, listed with their reason):", unfinished.size());
    for (const auto& n : unfinished) std::fprintf(out, " %s", n.c_str());
    std::fprintf(out, "\n");
  }
  write_json(o.json, results);
  return 0;
}

}  // namespace gcstream::cli
