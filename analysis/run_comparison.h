#pragma once
// A convergence study's table: each run of a suite (results.csv, as suite collect
// writes it) against one reference run of the same initial conditions, with each
// difference read against the scatter between seeds of the same model (a suite run
// with several Seed:value, its seed_scatter.json). A numerical choice is converged
// where every difference is within that scatter: the outcome changes less than the
// realisation does.
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace gcstream::analysis {

struct CsvTable;  // population_table.h

struct QuantityDifference {
  std::string quantity;  // the results.csv column
  double value = std::numeric_limits<double>::quiet_NaN(), reference = std::numeric_limits<double>::quiet_NaN();
  double difference = std::numeric_limits<double>::quiet_NaN();    // value - reference
  double seed_scatter = std::numeric_limits<double>::quiet_NaN();  // NaN: no scatter given for it
  bool has_scatter() const { return std::isfinite(seed_scatter); }
  bool within() const { return has_scatter() && std::abs(difference) <= seed_scatter; }
};

struct RunDifferences {
  std::string run;
  std::vector<QuantityDifference> quantities;  // those both runs have a value of
  std::size_t outside() const;                 // differences larger than their scatter
  std::size_t with_scatter() const;            // differences that have a scatter to compare with
  // sqrt(mean (difference / scatter)^2) over the quantities with a scatter > 0: ~0 for
  // runs that agree, ~sqrt(2) for two independent realisations (of a chaotic system,
  // runs of the same initial conditions whose forces differ end up as such); NaN for none.
  double rms_scaled_difference() const;
};

// The columns compared, those of `t` among: f_gc, subhalo_bound_fraction, r_com_kpc,
// subhalo_mass_3kpc_msun, subhalo_disruption_gyr, then each segmentation's w_pc,
// sigma_lz, sigma_vlos (w_pc, w_pc_10deg, ...).
std::vector<std::string> compared_columns(const CsvTable& t);

// Every finished run of `t` (state done) but the reference, in table order, against
// the run `reference` of `reference_table` (t itself, or another suite's table: candidate
// settings run apart from the reference). Throws std::runtime_error when `reference` is
// not a finished run of reference_table.
std::vector<RunDifferences> compare_with_reference(const CsvTable& t, const CsvTable& reference_table,
                                                   const std::string& reference,
                                                   const std::map<std::string, double>& seed_scatter);
inline std::vector<RunDifferences> compare_with_reference(const CsvTable& t, const std::string& reference,
                                                          const std::map<std::string, double>& seed_scatter) {
  return compare_with_reference(t, t, reference, seed_scatter);
}

}  // namespace gcstream::analysis
