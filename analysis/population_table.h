#pragma once
// The results table that `gcstream population` and `gcstream classify --streams` read:
// a CSV with a header row. Its column names are a contract shared with `suite collect`:
// the group column (`model` by default), `name`, and per statistic `w_pc`, `w_pc_err`,
// `sigma_lz`, `sigma_lz_err`, `sigma_vlos`, `sigma_vlos_err` for the default 5-degree
// segments, `w_pc_10deg`, `w_pc_10deg_err` (or `w_pc_err_10deg`), ... for other segment
// lengths; grid columns `Section:key`, `Seed:value` among them (seed_scatter.h).
#include <cstddef>
#include <string>
#include <vector>

#include "analysis/population.h"
#include "analysis/seed_scatter.h"

namespace gcstream::analysis {

struct CsvTable {
  std::string source;  // the file, for error messages
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::size_t> line;  // file line of each row
  int column(const std::string& name) const;  // -1 when absent
};

// Throws std::runtime_error naming the file (and line) when it cannot be read or a row
// has the wrong number of cells. Blank lines and lines starting with '#' are skipped.
CsvTable read_csv(const std::string& path);

// The column of `statistic` for segments of `segment_deg` degrees: `w_pc_10deg`, or for
// 5 degrees (the default of gcstream analyze) `w_pc_5deg` when present, else `w_pc`.
// Throws when the table has no such column.
std::string statistic_column(const CsvTable& t, const std::string& statistic, double segment_deg);

// A cell as a number: throws "FILE line N: COLUMN = 'cell' is not a finite number".
double cell_number(const CsvTable& t, std::size_t row, int column);
// As cell_number, but an empty cell or "nan" (not measured) is NaN.
double cell_number_or_nan(const CsvTable& t, std::size_t row, int column);

// The uncertainty column of `value_column`: value_column + "_err", or for a suffixed
// column such as w_pc_10deg also w_pc_err_10deg (as suite collect writes it) when the
// table has that one instead.
std::string error_column(const CsvTable& t, const std::string& value_column);

// Runs of one grid point that differ only in Seed:value (seed_scatter.h), in a fit:
enum class SeedHandling {
  intrinsic,  // each run is a stream: the scatter between seeds is part of sigma_x
  separate,   // a grid point's runs become one stream, their mean +- its uncertainty
};
SeedHandling parse_seed_handling(const std::string& name);  // "intrinsic" | "separate"

struct Group {
  std::string name;
  std::vector<std::string> stream_names;  // the `name` column, or "row N" (runs joined by '+' when merged)
  Measurements m;
  // Rows whose value and uncertainty cells are both empty: runs without a stream, as
  // `gcstream suite collect` lists them; left out of the fit, and named.
  std::vector<std::string> without_value;
  // The group's grid points with two or more seeds: their mean and scatter (either handling).
  std::vector<SeedPoint> seeds;
};

// A group with fewer than 3 streams (after merging seeds): too few for eq. 1, so left out
// of a fit and named, as in a suite whose runs are not all finished.
struct SkippedGroup {
  Group group;
  std::string reason;  // "2 streams with w_pc; eq. 1 needs at least 3"
};
struct Grouping {
  std::vector<Group> groups;          // >= 3 streams each, in order of first appearance
  std::vector<SkippedGroup> skipped;  // the others, in the same order
};

// The rows grouped by `group_column` (in order of first appearance), each with the values
// of `value_column` and their uncertainties `value_column`_err (> 0; for a suffixed column
// such as w_pc_10deg also w_pc_err_10deg). Throws on a missing column, a value that is not
// a finite number (an empty cell pair is a run without a stream, left out), an
// uncertainty <= 0, or when no group has 3 streams; smaller groups are in `skipped`.
Grouping group_streams(const CsvTable& t, const std::string& group_column, const std::string& value_column,
                       SeedHandling seeds = SeedHandling::intrinsic);

// As group_streams, but every group must have 3 streams: throws naming the first that has fewer.
std::vector<Group> group_measurements(const CsvTable& t, const std::string& group_column, const std::string& value_column,
                                      SeedHandling seeds = SeedHandling::intrinsic);

}  // namespace gcstream::analysis
