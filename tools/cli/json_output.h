#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/report_json.h"

namespace gcstream::cli {

// Writes `doc` to `path`, to stdout when path is "-", nowhere when it is empty. A file is written to a
// temporary name and renamed, so an existing output is never left half-written.
void write_json(const std::string& path, const nlohmann::json& doc);

// A number, or null where it is NaN or infinite (JSON has no NaN): analysis/report_json.h.
using analysis::finite_or_null;

// Where human-readable tables go: stderr when the JSON goes to stdout, else stdout.
std::FILE* table_stream(const std::string& json_path);

}  // namespace gcstream::cli
