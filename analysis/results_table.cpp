#include "analysis/results_table.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <utility>

#include "analysis/report_json.h"
#include "analysis/seed_scatter.h"

namespace gcstream::analysis {
namespace {

using nlohmann::json;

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

}  // namespace

std::string segment_suffix(double deg) {
  std::ostringstream s;
  s << "_" << deg << "deg";
  return s.str();
}

const std::vector<std::string>& results_statistics() {
  static const std::vector<std::string> stats{"w_pc", "w_pc_err", "sigma_lz", "sigma_lz_err", "sigma_vlos", "sigma_vlos_err"};
  return stats;
}

std::vector<std::string> results_columns(const std::vector<double>& segment_deg, const std::vector<std::string>& grid_keys) {
  std::vector<std::string> header{"name", "model", "r_p", "v_t", "f_gc", "n_stream"};
  for (std::size_t k = 0; k < segment_deg.size(); ++k)
    for (const auto& s : results_statistics()) header.push_back(s + (k ? segment_suffix(segment_deg[k]) : ""));
  for (const char* s : {"L0_over_Lcirc", "state", "status", "reason", "time_gyr", "subhalo_bound_fraction",
                        "remnant_mass_msun", "micro_galaxy_mass_msun", "r_com_kpc", "subhalo_mass_3kpc_msun",
                        "subhalo_disruption_gyr"})
    header.push_back(s);
  for (const auto& k : grid_keys) header.push_back(k);
  return header;
}

std::string results_csv(const json& records, const std::vector<double>& segment_deg, const std::vector<std::string>& grid_keys) {
  const std::vector<std::string> header = results_columns(segment_deg, grid_keys);
  std::string csv;
  for (std::size_t i = 0; i < header.size(); ++i) csv += (i ? "," : "") + header[i];
  csv += "\n";
  for (const auto& rec : records) {
    std::vector<std::string> cells;
    for (const auto& col : header) {
      json v;
      bool found = false;
      for (std::size_t k = 0; k < segment_deg.size() && !found; ++k)
        for (const auto& s : results_statistics())
          if (col == s + (k ? segment_suffix(segment_deg[k]) : "")) {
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
  return csv;
}

SeedScatter results_seed_scatter(const CsvTable& t, const std::vector<double>& segment_deg) {
  SeedScatter out;
  if (!has_seed_column(t)) return out;
  std::vector<std::pair<std::string, std::string>> columns{{"f_gc", ""},
                                                           {"subhalo_bound_fraction", ""},
                                                           {"r_com_kpc", ""},
                                                           {"subhalo_mass_3kpc_msun", ""},
                                                           {"subhalo_disruption_gyr", ""}};
  for (std::size_t k = 0; k < segment_deg.size(); ++k)
    for (const char* s : {"w_pc", "sigma_lz", "sigma_vlos"}) {
      const std::string col = std::string(s) + (k ? segment_suffix(segment_deg[k]) : "");
      columns.push_back({col, error_column(t, col)});
    }
  json& points = out.points;
  for (const auto& [col, err] : columns) {
    out.columns.push_back(col);
    for (const auto& p : seed_points(t, col, err)) {
      auto it = std::find_if(points.begin(), points.end(), [&](const json& j) { return j["point"] == p.point; });
      if (it == points.end()) {
        points.push_back({{"point", p.point}, {"statistics", json::object()}});
        it = points.end() - 1;
      }
      (*it)["statistics"][col] = seed_point_json(p, false);
    }
  }
  return out;
}

}  // namespace gcstream::analysis
