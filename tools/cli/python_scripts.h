#pragma once
// Running the tools/*.py figure scripts from a subcommand.
#include <string>

namespace gcstream::cli {

// The folder of the scripts: `given`, else $GCSTREAM_SCRIPTS, else this source tree's tools/.
std::string scripts_dir(const std::string& given);
// A file of this source tree, e.g. analysis/data/paper_populations.json.
std::string source_data_file(const std::string& relative);
// Python 3 with matplotlib and numpy: `given`, else /usr/bin/python3 (Debian's), else python3.
std::string python_interpreter(const std::string& given);
// A single-quoted shell word.
std::string quote(const std::string& s);

}  // namespace gcstream::cli
