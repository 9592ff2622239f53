#include "analysis/run_comparison.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "analysis/population_table.h"

namespace gcstream::analysis {
namespace {

bool finished(const CsvTable& t, std::size_t row) {
  const int state = t.column("state");
  return state < 0 || t.rows[row][state] == "done";
}

}  // namespace

std::size_t RunDifferences::outside() const {
  std::size_t n = 0;
  for (const auto& q : quantities) n += q.has_scatter() && !q.within();
  return n;
}

std::size_t RunDifferences::with_scatter() const {
  std::size_t n = 0;
  for (const auto& q : quantities) n += q.has_scatter();
  return n;
}

double RunDifferences::rms_scaled_difference() const {
  double sum = 0;
  std::size_t n = 0;
  for (const auto& q : quantities)
    if (q.has_scatter() && q.seed_scatter > 0) sum += std::pow(q.difference / q.seed_scatter, 2), ++n;
  return n ? std::sqrt(sum / n) : std::numeric_limits<double>::quiet_NaN();
}

std::vector<std::string> compared_columns(const CsvTable& t) {
  std::vector<std::string> out;
  for (const char* c : {"f_gc", "subhalo_bound_fraction", "r_com_kpc", "subhalo_mass_3kpc_msun", "subhalo_disruption_gyr"})
    if (t.column(c) >= 0) out.push_back(c);
  // The statistics of each segmentation, in the table's order of segment lengths.
  for (const auto& h : t.header)
    if (h.rfind("w_pc", 0) == 0 && h.find("_err") == std::string::npos) {
      const std::string suffix = h.substr(4);
      for (const char* s : {"w_pc", "sigma_lz", "sigma_vlos"})
        if (t.column(s + suffix) >= 0) out.push_back(s + suffix);
    }
  return out;
}

std::vector<RunDifferences> compare_with_reference(const CsvTable& t, const CsvTable& rt, const std::string& reference,
                                                   const std::map<std::string, double>& seed_scatter) {
  const int name = t.column("name"), ref_name = rt.column("name");
  if (name < 0) throw std::runtime_error(t.source + ": no 'name' column (not a suite collect table?)");
  if (ref_name < 0) throw std::runtime_error(rt.source + ": no 'name' column (not a suite collect table?)");
  std::size_t ref = rt.rows.size();
  for (std::size_t r = 0; r < rt.rows.size(); ++r)
    if (rt.rows[r][ref_name] == reference) ref = r;
  if (ref == rt.rows.size()) throw std::runtime_error(rt.source + ": no run named '" + reference + "'");
  if (!finished(rt, ref)) throw std::runtime_error(rt.source + ": the reference run '" + reference + "' is not finished");
  const bool same_table = &t == &rt;
  std::vector<RunDifferences> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if ((same_table && r == ref) || !finished(t, r)) continue;
    RunDifferences d;
    d.run = t.rows[r][name];
    for (const auto& c : compared_columns(t)) {
      if (rt.column(c) < 0) continue;
      QuantityDifference q;
      q.quantity = c;
      q.value = cell_number_or_nan(t, r, t.column(c));
      q.reference = cell_number_or_nan(rt, ref, rt.column(c));
      if (!std::isfinite(q.value) || !std::isfinite(q.reference)) continue;
      q.difference = q.value - q.reference;
      if (auto it = seed_scatter.find(c); it != seed_scatter.end() && std::isfinite(it->second)) q.seed_scatter = it->second;
      d.quantities.push_back(q);
    }
    out.push_back(d);
  }
  return out;
}

}  // namespace gcstream::analysis
