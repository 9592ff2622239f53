// gcstream table1: the derived columns of the paper's Table 1 (v_circ and the isotropic
// Jeans sigma_r at the GC launch radius, L0/Lcirc of each launch speed) for the four
// subhalo models, next to the printed values.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "cli/commands.h"
#include "cli/json_output.h"
#include "config/subhalo_presets.h"
#include "ic/jeans.h"
#include "potential/analytic.h"
#include "units.h"

namespace gcstream::cli {
namespace {

struct Table1Options {
  std::string json;
};

const char* sign_of(config::Sense s) { return s == config::Sense::Both ? "+-" : s == config::Sense::Prograde ? "+" : "-"; }

nlohmann::json run_table1(const Table1Options& o) {
  std::FILE* out = table_stream(o.json);
  std::fprintf(out, "Table 1: isolated, untruncated Dehnen subhaloes; G = %.7g kpc (km/s)^2/Msun\n", units::G);
  std::fprintf(out, "%-5s %9s %6s %5s %5s | %9s %7s %7s | %9s %7s %7s\n", "model", "M0[Msun]", "r0", "gamma",
               "r_p", "v_circ", "paper", "p/c-1", "sigma_r", "paper", "p/c-1");
  nlohmann::json records = nlohmann::json::array();
  double q_min = 1e9, q_max = 0, q_sum = 0;  // paper / computed over all 16 numbers
  for (const auto& row : config::table1_rows()) {
    const auto& preset = config::subhalo_preset(row.model);
    const potential::Dehnen halo(preset.M0, preset.r0, preset.gamma);  // isolated, untruncated
    const double v_circ = std::sqrt(halo.enclosed_mass(row.r_p) * units::G / row.r_p);
    const double sigma_r = ic::jeans_sigma_r(halo, row.r_p);
    for (double q : {row.v_circ / v_circ, row.sigma_r / sigma_r}) {
      q_min = std::min(q_min, q), q_max = std::max(q_max, q), q_sum += q;
    }
    std::fprintf(out, "%-5s %9.2e %6.2f %5.1f %5.2f | %9.3f %7.1f %+6.1f%% | %9.3f %7.1f %+6.1f%%\n",
                 row.model.c_str(), preset.M0, preset.r0, preset.gamma, row.r_p, v_circ, row.v_circ,
                 100 * (row.v_circ / v_circ - 1), sigma_r, row.sigma_r, 100 * (row.sigma_r / sigma_r - 1));
    nlohmann::json v_t = nlohmann::json::array(), sense = nlohmann::json::array(),
                   ratio = nlohmann::json::array(), ratio_paper = nlohmann::json::array(),
                   v_t_kpc_gyr = nlohmann::json::array();
    std::string line_v = "      v_t [km/s]  ", line_l = "      L0/Lcirc    ", line_p = "      paper       ";
    char buf[64];
    for (const auto& l : row.launches) {
      const double L = l.v_t / v_circ;
      std::snprintf(buf, sizeof buf, "%3s%-5.1f", sign_of(l.sense), l.v_t);
      line_v += buf;
      std::snprintf(buf, sizeof buf, "%3s%-5.2f", sign_of(l.sense), L);
      line_l += buf;
      std::snprintf(buf, sizeof buf, "%3s%-5.1f", sign_of(l.sense), l.L0_over_Lcirc);
      line_p += buf;
      v_t.push_back(l.v_t);
      sense.push_back(sign_of(l.sense));
      ratio.push_back(L);
      ratio_paper.push_back(l.L0_over_Lcirc);
      v_t_kpc_gyr.push_back(l.v_t / units::time_unit_gyr);
    }
    std::fprintf(out, "%s\n%s\n%s\n", line_v.c_str(), line_l.c_str(), line_p.c_str());
    records.push_back({{"model", row.model}, {"M0", preset.M0}, {"r0", preset.r0}, {"gamma", preset.gamma},
                       {"r_p", row.r_p}, {"v_circ", v_circ}, {"v_circ_paper", row.v_circ},
                       {"v_circ_rel_diff", row.v_circ / v_circ - 1}, {"sigma_r", sigma_r},
                       {"sigma_r_paper", row.sigma_r}, {"sigma_r_rel_diff", row.sigma_r / sigma_r - 1},
                       {"v_t", v_t}, {"sense", sense}, {"v_t_kpc_per_gyr", v_t_kpc_gyr},
                       {"L0_over_Lcirc", ratio}, {"L0_over_Lcirc_paper", ratio_paper}});
  }
  // The printed columns sit below the closed forms by one common factor (not a
  // truncation or softening effect, which would differ between rows): show it.
  std::fprintf(out, "paper/computed over the 16 printed v_circ and sigma_r: mean %.4f, range %.4f-%.4f; "
               "1 kpc/Gyr = %.6f km/s\n", q_sum / 16, q_min, q_max, units::time_unit_gyr);
  return records;
}

}  // namespace

Action add_table1_command(CLI::App& app) {
  const auto [sub, o] = add_subcommand<Table1Options>(
      app, "table1", "The paper's Table 1: v_circ, Jeans sigma_r and L0/Lcirc of the subhalo models");
  add_json_option(sub, o->json, "the rows");
  return reporting(o, &Table1Options::json, run_table1);
}

}  // namespace gcstream::cli
