#pragma once
// The inputs and records of `gcstream classify` (and the Python package's
// gcstream.classify): populations from the JSON of `gcstream population` (or the
// paper's, analysis/data/paper_populations.json), streams from a CSV, and one record
// per stream with the probabilities, likelihoods and tail probabilities.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/population_classify.h"
#include "analysis/population_table.h"

namespace gcstream::analysis {

// Populations from a document of `gcstream population --json` (an array of records, or
// an object with "records"); records skipped: true are passed over. Throws
// std::runtime_error starting with `where` (the file) for a malformed record, no
// population, or one check_population refuses.
std::vector<Population> populations_from_json(const nlohmann::json& doc, const std::string& where);
// The same from a file; throws when it cannot be opened or is not JSON.
std::vector<Population> read_populations(const std::string& path);

// Streams of a table: a name column and any of the statistic columns and their _err
// columns (an empty cell: not measured). Throws naming t.source and the line.
std::vector<Observation> streams_from_table(const CsvTable& t);
std::vector<Observation> read_streams(const std::string& path);

// One stream's record: name, statistics_used, values, p_<kind>, p_<population> (null
// for the paper's groups that are not among `pops`), log_likelihood, tail_probability,
// most_probable, far_from_all.
nlohmann::json classification_record(const Observation& obs, const std::vector<Population>& pops, const Classification& c);

}  // namespace gcstream::analysis
