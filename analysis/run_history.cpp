#include "analysis/run_history.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "analysis/population_table.h"

namespace gcstream::analysis {
namespace {

// A diagnostics cell: "nan" (not measured at that row) and empty cells read as NaN.
double cell_or_nan(const CsvTable& t, std::size_t row, int column) {
  return column < 0 ? std::numeric_limits<double>::quiet_NaN() : cell_number_or_nan(t, row, column);
}

int required_column(const CsvTable& t, const std::string& name) {
  const int c = t.column(name);
  if (c < 0) throw std::runtime_error(t.source + ": no column '" + name + "' (not a gcstream diagnostics file?)");
  return c;
}

}  // namespace

RunHistory read_run_history(const std::string& diagnostics_csv) {
  const CsvTable t = read_csv(diagnostics_csv);
  if (t.rows.empty()) throw std::runtime_error(diagnostics_csv + ": no diagnostics rows");
  const int time = required_column(t, "time_gyr"), r_com = required_column(t, "r_com_kpc"),
            m3 = required_column(t, "subhalo_mass_3kpc"), bound = required_column(t, "subhalo_bound_mass");
  RunHistory h;
  const std::size_t last = t.rows.size() - 1;
  h.time_gyr = cell_or_nan(t, last, time);
  h.r_com_kpc = cell_or_nan(t, last, r_com);
  h.subhalo_mass_3kpc_msun = cell_or_nan(t, last, m3);
  double first = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double m = cell_or_nan(t, r, bound);
    if (!std::isfinite(m)) continue;
    if (!std::isfinite(first)) first = m;
    if (first > 0 && m < 0.01 * first) {
      h.subhalo_disruption_gyr = cell_or_nan(t, r, time);
      break;
    }
  }
  return h;
}

}  // namespace gcstream::analysis
