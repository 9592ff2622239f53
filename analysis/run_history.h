#pragma once
// What a run's diagnostics.csv says about its end and its subhalo's life, for the suite
// table: the GC-subhalo distance and the subhalo's mass within 3 kpc at the last row,
// and when the subhalo's bound mass fell below 1% of its first value.
#include <limits>
#include <string>

namespace gcstream::analysis {

struct RunHistory {
  double time_gyr = std::numeric_limits<double>::quiet_NaN();            // of the last row
  double r_com_kpc = std::numeric_limits<double>::quiet_NaN();           // GC centre to subhalo centre
  double subhalo_mass_3kpc_msun = std::numeric_limits<double>::quiet_NaN();
  // First time the bound mass (rows where it was measured) is below 1% of the first
  // measured value; NaN while the subhalo survives or where it was never measured.
  double subhalo_disruption_gyr = std::numeric_limits<double>::quiet_NaN();
};

// Throws std::runtime_error (one line naming the file) for a missing or malformed file,
// or one without data rows.
RunHistory read_run_history(const std::string& diagnostics_csv);

}  // namespace gcstream::analysis
