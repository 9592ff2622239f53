#include "analysis/population_table.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace gcstream::analysis {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// One CSV line: comma separated, double-quoted cells may hold commas ("" is a quote).
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cell += '"', ++i;
      else if (c == '"') quoted = false;
      else cell += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(trim(cell)), cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(trim(cell));
  return cells;
}

std::string format_deg(double deg) {
  std::ostringstream s;
  s << deg;
  return s.str();
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the results table");
  CsvTable t;
  t.source = path;
  std::string text;
  for (std::size_t n = 1; std::getline(in, text); ++n) {
    if (trim(text).empty() || trim(text)[0] == '#') continue;
    auto cells = split_csv(text);
    if (t.header.empty()) {
      t.header = std::move(cells);
      continue;
    }
    if (cells.size() != t.header.size())
      throw std::runtime_error(path + " line " + std::to_string(n) + ": " + std::to_string(cells.size()) +
                               " cells where the header has " + std::to_string(t.header.size()));
    t.rows.push_back(std::move(cells));
    t.line.push_back(n);
  }
  if (t.header.empty()) throw std::runtime_error(path + ": empty results table (no header row)");
  return t;
}

std::string statistic_column(const CsvTable& t, const std::string& statistic, double segment_deg) {
  const std::string suffixed = statistic + "_" + format_deg(segment_deg) + "deg";
  if (t.column(suffixed) >= 0) return suffixed;
  if (segment_deg == 5.0 && t.column(statistic) >= 0) return statistic;
  throw std::runtime_error(t.source + ": no column '" + (segment_deg == 5.0 ? statistic : suffixed) + "' for " +
                           statistic + " with " + format_deg(segment_deg) + "-degree segments");
}

double cell_number(const CsvTable& t, std::size_t row, int column) {
  const std::string& cell = t.rows[row][column];
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || *end != '\0' || !std::isfinite(v))
    throw std::runtime_error(t.source + " line " + std::to_string(t.line[row]) + ": " + t.header[column] + " = '" +
                             cell + "' is not a finite number");
  return v;
}

double cell_number_or_nan(const CsvTable& t, std::size_t row, int column) {
  const std::string& cell = t.rows[row][column];
  if (cell.empty() || cell == "nan" || cell == "NaN") return std::numeric_limits<double>::quiet_NaN();
  return cell_number(t, row, column);
}

std::string error_column(const CsvTable& t, const std::string& value_column) {
  const std::string plain = value_column + "_err";
  const auto at = value_column.rfind('_');
  const bool suffixed = at != std::string::npos && value_column.size() > 3 &&
                        value_column.compare(value_column.size() - 3, 3, "deg") == 0;
  if (t.column(plain) >= 0 || !suffixed) return plain;
  const std::string inner = value_column.substr(0, at) + "_err" + value_column.substr(at);
  return t.column(inner) >= 0 ? inner : plain;
}

SeedHandling parse_seed_handling(const std::string& name) {
  if (name == "intrinsic") return SeedHandling::intrinsic;
  if (name == "separate") return SeedHandling::separate;
  throw std::invalid_argument("unknown seed handling '" + name + "' (intrinsic or separate)");
}

namespace {

// The group's rows by grid point: their seed points, and with `merge` one stream per point.
void gather_seeds(const CsvTable& t, const std::vector<std::size_t>& rows, bool merge, Group& g) {
  Group merged{g.name, {}, {}, g.without_value, {}};
  // Members are positions in `rows`, which are those of g's streams.
  for (const auto& point : group_by_grid_point(t, rows)) {
    std::vector<double> x, err;
    std::string names;
    for (std::size_t i : point.members) {
      x.push_back(g.m.x[i]), err.push_back(g.m.err[i]);
      names += (names.empty() ? "" : "+") + g.stream_names[i];
    }
    const SeedSummary s = summarize_seeds(x, err);
    if (point.members.size() >= 2) {
      SeedPoint p{point.point, {}, s};
      for (std::size_t i : point.members) p.runs.push_back(g.stream_names[i]);
      g.seeds.push_back(p);
    }
    merged.stream_names.push_back(names);
    merged.m.x.push_back(s.mean);
    merged.m.err.push_back(s.mean_err);
  }
  if (merge) {
    merged.seeds = g.seeds;
    g = merged;
  }
}

// The groups of the table, each with all its streams (seeds merged with `separate`).
std::vector<Group> all_groups(const CsvTable& t, const std::string& group_column, const std::string& value_column,
                              SeedHandling seeds) {
  const std::string err_column = error_column(t, value_column);
  const int g = t.column(group_column), v = t.column(value_column), e = t.column(err_column);
  const int name = t.column("name");
  if (g < 0) throw std::runtime_error(t.source + ": no group column '" + group_column + "'");
  if (v < 0) throw std::runtime_error(t.source + ": no column '" + value_column + "'");
  if (e < 0) throw std::runtime_error(t.source + ": no column '" + err_column + "' (the uncertainties of " + value_column + ")");
  std::vector<Group> groups;
  std::vector<std::vector<std::size_t>> rows;  // per group, the rows of its streams
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string& key = t.rows[r][g];
    if (key.empty()) throw std::runtime_error(t.source + " line " + std::to_string(t.line[r]) + ": empty " + group_column);
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& gr) { return gr.name == key; });
    if (it == groups.end()) it = groups.insert(groups.end(), Group{key, {}, {}, {}, {}}), rows.emplace_back();
    const std::string row_name = name >= 0 && !t.rows[r][name].empty() ? t.rows[r][name] : "row " + std::to_string(t.line[r]);
    if (trim(t.rows[r][v]).empty() && trim(t.rows[r][e]).empty()) {
      it->without_value.push_back(row_name);
      continue;
    }
    const double x = cell_number(t, r, v), err = cell_number(t, r, e);
    if (err <= 0)
      throw std::runtime_error(t.source + " line " + std::to_string(t.line[r]) + ": " + t.header[e] + " = " + t.rows[r][e] +
                               ": uncertainties must be positive");
    it->stream_names.push_back(row_name);
    it->m.x.push_back(x);
    it->m.err.push_back(err);
    rows[it - groups.begin()].push_back(r);
  }
  if (groups.empty()) throw std::runtime_error(t.source + ": no rows");
  if (has_seed_column(t))
    for (std::size_t k = 0; k < groups.size(); ++k) gather_seeds(t, rows[k], seeds == SeedHandling::separate, groups[k]);
  return groups;
}

// "2 streams with w_pc (seeds merged)": what a group has, for the messages.
std::string stream_count(const Group& g, const std::string& value_column, SeedHandling seeds) {
  return std::to_string(g.m.size()) + " stream" + (g.m.size() == 1 ? "" : "s") + " with " + value_column +
         (seeds == SeedHandling::separate ? " (seeds merged)" : "");
}

}  // namespace

Grouping group_streams(const CsvTable& t, const std::string& group_column, const std::string& value_column,
                       SeedHandling seeds) {
  Grouping out;
  std::string too_few;  // every group's count, for the error when none can be fitted
  for (auto& g : all_groups(t, group_column, value_column, seeds)) {
    if (g.m.size() >= 3) {
      out.groups.push_back(std::move(g));
      continue;
    }
    const std::string count = stream_count(g, value_column, seeds);
    too_few += (too_few.empty() ? "group '" : ", group '") + g.name + "' has " + count;
    out.skipped.push_back({std::move(g), count + "; eq. 1 needs at least 3"});
  }
  if (out.groups.empty()) throw std::runtime_error(t.source + ": no group to fit: " + too_few + "; eq. 1 needs at least 3 per group");
  return out;
}

std::vector<Group> group_measurements(const CsvTable& t, const std::string& group_column, const std::string& value_column,
                                      SeedHandling seeds) {
  const auto groups = all_groups(t, group_column, value_column, seeds);
  for (const auto& gr : groups)
    if (gr.m.size() < 3)
      throw std::runtime_error(t.source + ": group '" + gr.name + "' has " + stream_count(gr, value_column, seeds) +
                               "; eq. 1 needs at least 3 per group");
  return groups;
}

}  // namespace gcstream::analysis
