#pragma once
// A suite's results table (`gcstream suite collect`, host/results/): from one record per
// run (name, state, the manifest's columns and grid parameters, the measured f_GC,
// statistics per segment length, history columns) to DIR/results.csv, whose columns are
// the contract population_table.h reads; and the mean and scatter between the seeds of
// each grid point (seed_scatter.h), as DIR/seed_scatter.json holds them.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/population_table.h"

namespace gcstream::analysis {

// The column suffix of a segment length after the first: "_10deg".
std::string segment_suffix(double deg);

// The statistics of each segment length in results.csv: w_pc, w_pc_err, sigma_lz,
// sigma_lz_err, sigma_vlos, sigma_vlos_err.
const std::vector<std::string>& results_statistics();

// results.csv's header: name, model, r_p, v_t, f_gc, n_stream, the statistics of each
// segment length (suffixed after the first), L0_over_Lcirc, state, status, reason,
// time_gyr, subhalo_bound_fraction, remnant_mass_msun, micro_galaxy_mass_msun,
// r_com_kpc, subhalo_mass_3kpc_msun, subhalo_disruption_gyr, then the grid keys.
std::vector<std::string> results_columns(const std::vector<double>& segment_deg, const std::vector<std::string>& grid_keys);

// The CSV text of the records: a statistic cell from record["statistics"][k], a grid
// key's from record["parameters"], any other column from the record's own key; empty
// where a record has none. Numbers as %.10g, strings quoted where they hold , or ".
std::string results_csv(const nlohmann::json& records, const std::vector<double>& segment_deg,
                        const std::vector<std::string>& grid_keys);

// Per grid point with several seeds (the table's Seed:value column): the mean and scatter
// of f_gc, subhalo_bound_fraction, the history columns and each segment length's w_pc,
// sigma_lz, sigma_vlos. `points` is seed_scatter.json ([{point, statistics: {column:
// seed_point_json}}], empty without Seed:value); `columns` the columns in table order.
struct SeedScatter {
  nlohmann::json points = nlohmann::json::array();
  std::vector<std::string> columns;
};
SeedScatter results_seed_scatter(const CsvTable& t, const std::vector<double>& segment_deg);

}  // namespace gcstream::analysis
