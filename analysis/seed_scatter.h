#pragma once
// Realisations in a results table: runs that differ only in their seed (a suite whose grid
// holds `Seed:value`, as examples/suites/SCo-seeds.yaml). A grid point is the values of a
// row's grid columns (`Section:key`, as `suite collect` writes them) other than
// Seed:value; the mean of its runs and the scatter between them measure how far one
// realisation stands from another with every parameter the same.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace gcstream::analysis {

struct CsvTable;  // population_table.h

inline constexpr const char* kSeedColumn = "Seed:value";

// Whether the table has the Seed:value column (otherwise every run is its own point).
bool has_seed_column(const CsvTable& t);

// A row's grid point: "Section:key=value" of each grid column but Seed:value, joined by
// ", "; "" when Seed:value is the only grid column (every run is one point).
std::string grid_point(const CsvTable& t, std::size_t row);

// The given rows of t grouped by grid_point(), in order of first appearance: each
// group's point and its members as positions in `rows`.
struct GridPointMembers {
  std::string point;
  std::vector<std::size_t> members;
};
std::vector<GridPointMembers> group_by_grid_point(const CsvTable& t, const std::vector<std::size_t>& rows);

struct SeedSummary {
  std::size_t n = 0;
  double mean = std::numeric_limits<double>::quiet_NaN();
  // Sample standard deviation between the runs (n - 1 in the denominator); NaN for n < 2.
  double scatter = std::numeric_limits<double>::quiet_NaN();
  // The mean's uncertainty: max(scatter, rms measurement error) / sqrt(n). The scatter
  // already holds the measurement errors, but from two or three runs it can come out
  // far smaller than they are by chance.
  double mean_err = std::numeric_limits<double>::quiet_NaN();
};

// Of values x with uncertainties err (empty: none, as f_GC). Throws std::invalid_argument
// for no values or err of another size.
SeedSummary summarize_seeds(const std::vector<double>& x, const std::vector<double>& err);

struct SeedPoint {
  std::string point;              // grid_point() of its runs
  std::vector<std::string> runs;  // the `name` column, or "row N"
  SeedSummary summary;
};

// Per grid point with at least two runs that have a value of `column` (empty cells, runs
// without a stream or not finished, are skipped), in order of first appearance. With
// err_column "" the mean's uncertainty is the scatter's alone. Empty without Seed:value.
// Throws (as cell_number) for a cell that is not a number.
std::vector<SeedPoint> seed_points(const CsvTable& t, const std::string& column, const std::string& err_column);

// The between-seed standard deviation pooled over points, sqrt(sum (n-1) s^2 / sum (n-1));
// NaN without points.
double pooled_seed_scatter(const std::vector<SeedPoint>& points);

}  // namespace gcstream::analysis
