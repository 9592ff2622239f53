#include "suite/run_naming.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "config/run_config.h"

namespace gcstream::suite {

std::string value_label(const std::string& name, const std::string& value) {
  const auto colon = name.find(':');
  const std::string section = name.substr(0, colon), key = name.substr(colon + 1);
  if (name == "Subhalo:model") return value;
  // A section's lone "value" (Seed:value) is named after its section: "seed3", not "value3".
  std::string label;
  for (char c : key == "value" ? section : key)
    if (c != '_') label += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::string v = value;
  const auto* spec = config::find_parameter(section, key);
  char* end = nullptr;
  const double x = std::strtod(value.c_str(), &end);
  if (spec && spec->type == config::ParamType::Real && end && *end == '\0' && !value.empty()) {
    // The shortest text that reads back to x, with a decimal point: 1 -> "1.0".
    char buf[40];
    const bool fixed = x == 0 || (std::fabs(x) >= 1e-4 && std::fabs(x) < 1e6);
    for (int p = fixed ? 0 : 1; p <= 17; ++p) {
      std::snprintf(buf, sizeof buf, fixed ? "%.*f" : "%.*g", p, x);
      if (std::strtod(buf, nullptr) == x) break;
    }
    v = buf;
    if (v.find_first_of(".en") == std::string::npos) v += ".0";
  }
  return label + v;
}

std::string run_name(const std::vector<std::pair<std::string, std::string>>& parameters) {
  std::string name;
  for (const auto& [key, value] : parameters) name += (name.empty() ? "" : "_") + value_label(key, value);
  for (auto& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '+' && c != '-' && c != '_') c = '_';
  return name;
}

std::int64_t derived_seed(std::int64_t suite_seed, const std::string& name) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : std::to_string(suite_seed) + "/" + name) h = (h ^ c) * 0x100000001b3ull;
  return static_cast<std::int64_t>(h % 2147483647ull) + 1;
}

}  // namespace gcstream::suite
