#include "analysis/seed_scatter.h"

#include "analysis/population_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gcstream::analysis {

bool has_seed_column(const CsvTable& t) { return t.column(kSeedColumn) >= 0; }

std::string grid_point(const CsvTable& t, std::size_t row) {
  std::string point;
  for (std::size_t c = 0; c < t.header.size(); ++c) {
    const std::string& h = t.header[c];
    if (h.find(':') == std::string::npos || h == kSeedColumn) continue;
    point += (point.empty() ? "" : ", ") + h + "=" + t.rows[row][c];
  }
  return point;
}

SeedSummary summarize_seeds(const std::vector<double>& x, const std::vector<double>& err) {
  if (x.empty()) throw std::invalid_argument("summarize_seeds: no values");
  if (!err.empty() && err.size() != x.size()) throw std::invalid_argument("summarize_seeds: one uncertainty per value");
  SeedSummary s;
  s.n = x.size();
  double sum = 0;
  for (double v : x) sum += v;
  s.mean = sum / s.n;
  double floor = 0;
  if (!err.empty()) {
    double e2 = 0;
    for (double e : err) e2 += e * e;
    floor = std::sqrt(e2 / s.n);
  }
  if (s.n >= 2) {
    double ss = 0;
    for (double v : x) ss += (v - s.mean) * (v - s.mean);
    s.scatter = std::sqrt(ss / (s.n - 1));
    s.mean_err = std::max(s.scatter, floor) / std::sqrt(double(s.n));
  } else if (!err.empty()) {
    s.mean_err = floor;
  }
  return s;
}

std::vector<GridPointMembers> group_by_grid_point(const CsvTable& t, const std::vector<std::size_t>& rows) {
  std::vector<GridPointMembers> groups;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string key = grid_point(t, rows[i]);
    auto it = std::find_if(groups.begin(), groups.end(), [&](const GridPointMembers& g) { return g.point == key; });
    if (it == groups.end()) it = groups.insert(groups.end(), GridPointMembers{key, {}});
    it->members.push_back(i);
  }
  return groups;
}

std::vector<SeedPoint> seed_points(const CsvTable& t, const std::string& column, const std::string& err_column) {
  std::vector<SeedPoint> points;
  if (!has_seed_column(t)) return points;
  const int v = t.column(column), e = err_column.empty() ? -1 : t.column(err_column), name = t.column("name");
  if (v < 0) throw std::runtime_error(t.source + ": no column '" + column + "'");
  if (!err_column.empty() && e < 0) throw std::runtime_error(t.source + ": no column '" + err_column + "'");
  std::vector<std::size_t> with_value;
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    if (!t.rows[r][v].empty()) with_value.push_back(r);
  for (const auto& g : group_by_grid_point(t, with_value)) {
    if (g.members.size() < 2) continue;
    SeedPoint p{g.point, {}, {}};
    std::vector<double> x, err;
    for (std::size_t i : g.members) {
      const std::size_t r = with_value[i];
      p.runs.push_back(name >= 0 && !t.rows[r][name].empty() ? t.rows[r][name] : "row " + std::to_string(t.line[r]));
      x.push_back(cell_number(t, r, v));
      if (e >= 0) err.push_back(cell_number(t, r, e));
    }
    p.summary = summarize_seeds(x, err);
    points.push_back(p);
  }
  return points;
}

double pooled_seed_scatter(const std::vector<SeedPoint>& points) {
  double ss = 0, dof = 0;
  for (const auto& p : points) {
    if (p.summary.n < 2) continue;
    ss += (p.summary.n - 1) * p.summary.scatter * p.summary.scatter;
    dof += p.summary.n - 1;
  }
  return dof > 0 ? std::sqrt(ss / dof) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace gcstream::analysis
