#pragma once
#include <string>

namespace gcstream::run {

// Makes `dir` ready for a new run: created if missing; an existing non-empty directory
// is refused (one line naming it and the flag) unless overwrite is true.
void prepare_output_directory(const std::string& dir, bool overwrite);

// Writes text to path through a temporary file and a rename (never half a file).
void write_text_atomically(const std::string& path, const std::string& text);

}  // namespace gcstream::run
