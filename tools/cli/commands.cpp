#include "cli/commands.h"

namespace gcstream::cli {

CLI::Option* add_json_option(CLI::App* sub, std::string& path, const std::string& what) {
  return sub->add_option("--json", path, "Also write " + what + " as JSON to FILE ('-' for stdout)");
}

}  // namespace gcstream::cli
