#include "suite/suite_spec.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "config/run_config.h"
#include "suite/suite_error.h"

namespace gcstream::suite {
namespace {

namespace fs = std::filesystem;

std::string at(const std::string& source, const YAML::Node& n) {
  return source + ":" + std::to_string(n.Mark().line + 1);
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : sep) + s;
  return out;
}

// "Section:key" must name a key of the run-config schema (what: "grid key", "Set key").
void check_key(const std::string& name, const std::string& where, const char* what = "grid key") {
  const auto colon = name.find(':');
  if (colon == std::string::npos)
    throw SuiteError(where + ": " + what + " '" + name + "' is not of the form Section:key");
  const std::string section = name.substr(0, colon), key = name.substr(colon + 1);
  if (config::find_parameter(section, key)) return;
  const auto keys = config::schema_keys(section);
  if (keys.empty())
    throw SuiteError(where + ": " + what + " '" + name + "' does not exist: no section '" + section + "' (sections: " +
                     join(config::schema_sections(), ", ") + ")");
  throw SuiteError(where + ": " + what + " '" + name + "' does not exist (" + section + " has: " + join(keys, ", ") + ")");
}

std::vector<std::string> scalars(const YAML::Node& n, const std::string& what, const std::string& where) {
  std::vector<std::string> out;
  if (n.IsScalar()) return {n.Scalar()};
  if (!n.IsSequence()) throw SuiteError(where + ": " + what + ": expected a list of values");
  for (const auto& v : n) {
    if (!v.IsScalar()) throw SuiteError(where + ": " + what + ": expected scalar values");
    out.push_back(v.Scalar());
  }
  return out;
}

// {from, to, step}: from, from + step, ... up to to (included within rounding).
std::vector<std::string> range_values(const YAML::Node& n, const std::string& what, const std::string& where) {
  double from = 0, to = 0, step = 0;
  try {
    from = n["from"].as<double>(), to = n["to"].as<double>(), step = n["step"].as<double>();
  } catch (const YAML::Exception&) {
    throw SuiteError(where + ": " + what + ": a range needs numbers from, to and step");
  }
  if (!(step > 0) || !(to >= from)) throw SuiteError(where + ": " + what + ": a range needs step > 0 and to >= from");
  const double count = std::floor((to - from) / step + 1e-9) + 1;
  if (count > 10000) throw SuiteError(where + ": " + what + ": a range of more than 10000 values");
  std::vector<std::string> out;
  for (long i = 0; i < static_cast<long>(count); ++i) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.12g", from + i * step);
    out.push_back(buf);
  }
  return out;
}

GridAxis parse_axis(const std::string& name, const YAML::Node& n, const std::string& source) {
  const std::string where = at(source, n);
  check_key(name, where);
  GridAxis a;
  a.name = name;
  a.source = where;
  if (n.IsScalar() && n.Scalar() == "table1") {
    if (name != "Cluster:v_t") throw SuiteError(where + ": " + name + ": 'table1' is for Cluster:v_t only");
    a.table1 = true;
    a.per = {"Subhalo:model", "Cluster:r_p"};
    return a;
  }
  if (n.IsMap() && n["from"]) {
    a.values = range_values(n, name, where);
  } else if (n.IsMap()) {
    if (!n["per"] || !n["values"] || !n["values"].IsMap())
      throw SuiteError(where + ": " + name + ": expected a list, a range {from, to, step}, 'table1' or {per: [keys], values: {...}}");
    a.per = scalars(n["per"], name + ": per", where);
    for (const auto& k : a.per) check_key(k, where);
    for (const auto& entry : n["values"]) {
      std::vector<std::string> combo;
      std::stringstream ss(entry.first.Scalar());
      for (std::string part; std::getline(ss, part, ',');) {
        part.erase(0, part.find_first_not_of(" \t"));
        part.erase(part.find_last_not_of(" \t") + 1);
        combo.push_back(part);
      }
      if (combo.size() != a.per.size())
        throw SuiteError(at(source, entry.first) + ": " + name + ": '" + entry.first.Scalar() + "' should give " +
                         std::to_string(a.per.size()) + " values (" + join(a.per, ",") + ")");
      a.table.push_back({combo, scalars(entry.second, name, at(source, entry.second))});
      if (a.table.back().second.empty()) throw SuiteError(at(source, entry.second) + ": grid key " + name + " has no values");
    }
    if (a.table.empty()) throw SuiteError(where + ": grid key " + name + " has no values");
  } else {
    a.values = scalars(n, name, where);
  }
  if (!a.table1 && a.table.empty() && a.values.empty()) throw SuiteError(where + ": grid key " + name + " has no values");
  return a;
}

std::string read_file(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw SuiteError("cannot open " + what + " '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// An inline Base block as the suite file's own lines, behind as many empty lines as
// precede it, so that an error in it names the suite file's line (a block mapping may sit
// indented at the top of a document). "" for a Base on its key's line (a flow map).
std::string inline_base_text(const std::string& text, const YAML::Node& root, const YAML::Node& base) {
  int key_line = -1;
  for (const auto& s : root)
    if (s.first.Scalar() == "Base") key_line = s.first.Mark().line;
  if (key_line < 0 || base.Mark().line <= key_line) return "";
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::string out(static_cast<std::size_t>(key_line) + 1, '\n');
  for (std::size_t i = static_cast<std::size_t>(key_line) + 1; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    // The block ends at the next top-level key (a line that starts in column 0, not a comment).
    if (!l.empty() && l[0] != ' ' && l[0] != '\t' && l[0] != '#') break;
    out += l + "\n";
  }
  return out;
}

}  // namespace

SuiteSpec parse_suite(const std::string& text, const std::string& source, const std::string& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SuiteError(source + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) throw SuiteError(source + ": expected the sections Suite, Base, Set (optional) and Grid");
  for (const auto& s : root) {
    const std::string k = s.first.Scalar();
    if (k != "Suite" && k != "Base" && k != "Set" && k != "Grid")
      throw SuiteError(at(source, s.first) + ": unknown section '" + k + "' (a suite has Suite, Base, Set and Grid)");
  }
  SuiteSpec spec;
  spec.source = source;
  spec.name = fs::path(source).stem().string();
  if (const auto s = root["Suite"]) {
    for (const auto& e : s) {
      const std::string k = e.first.Scalar();
      if (k == "name") spec.name = e.second.Scalar();
      else if (k == "seed") {
        try {
          spec.seed = e.second.as<std::int64_t>();
        } catch (const YAML::Exception&) {
          throw SuiteError(at(source, e.second) + ": Suite:seed must be a non-negative integer");
        }
        if (spec.seed < 0) throw SuiteError(at(source, e.second) + ": Suite:seed must be a non-negative integer");
      } else
        throw SuiteError(at(source, e.first) + ": unknown key Suite:" + k + " (Suite has: name, seed)");
    }
  }
  if (spec.name.empty() || spec.name.find_first_of("/ \t") != std::string::npos)
    throw SuiteError(source + ": Suite:name '" + spec.name + "' must be a word without '/' or spaces");

  const auto base = root["Base"];
  if (!base) throw SuiteError(source + ": no Base section (a run config path or its sections inline)");
  if (base.IsScalar()) {
    const fs::path p = fs::path(base.Scalar()).is_absolute() ? fs::path(base.Scalar()) : fs::path(base_dir) / base.Scalar();
    spec.base_source = p.lexically_normal().string();
    spec.base_yaml = read_file(spec.base_source, "base config");
  } else if (base.IsMap()) {
    spec.base_yaml = inline_base_text(text, root, base);
    spec.base_source = spec.base_yaml.empty() ? source + ":Base" : source;
    if (spec.base_yaml.empty()) {  // a flow map on the key's line: its own text, numbered from 1
      YAML::Emitter e;
      e << base;
      spec.base_yaml = e.c_str();
    }
  } else {
    throw SuiteError(at(source, base) + ": Base must be a run config path or its sections");
  }

  if (const auto set = root["Set"]; set && !set.IsNull()) {
    if (!set.IsMap()) throw SuiteError(at(source, set) + ": Set must map Section:key names to one value each");
    std::set<std::string> seen;
    for (const auto& e : set) {
      const std::string name = e.first.Scalar(), where = at(source, e.first);
      check_key(name, where, "Set key");
      // The plan writes these for every run: a Set value would be overwritten.
      if (name == "Seed:value")
        throw SuiteError(where + ": Seed:value cannot be Set (runs get seeds from Suite:seed and their names; a Grid list of Seed:value fixes them)");
      if (name == "Output:directory")
        throw SuiteError(where + ": Output:directory cannot be Set (each run writes to runs/NAME of the suite)");
      if (!seen.insert(name).second) throw SuiteError(where + ": Set key " + name + " appears twice");
      if (!e.second.IsScalar()) throw SuiteError(where + ": Set key " + name + ": expected one value (lists go in Grid)");
      spec.set.push_back({name, e.second.Scalar(), where});
    }
  }

  const auto grid = root["Grid"];
  if (!grid || grid.IsNull() || (grid.IsMap() && grid.size() == 0))
    throw SuiteError(source + ": the grid is empty (Grid: lists of values for Section:key names)");
  if (!grid.IsMap()) throw SuiteError(at(source, grid) + ": Grid must map Section:key names to values");
  std::set<std::string> seen;
  for (const auto& e : grid) {
    const std::string name = e.first.Scalar();
    if (!seen.insert(name).second) throw SuiteError(at(source, e.first) + ": grid key " + name + " appears twice");
    for (const auto& fixed : spec.set)
      if (fixed.key == name) throw SuiteError(at(source, e.first) + ": " + name + " is both in Set and in the Grid");
    spec.grid.push_back(parse_axis(name, e.second, source));
  }
  YAML::Emitter g;
  g << grid;
  spec.grid_yaml = g.c_str();
  return spec;
}

SuiteSpec load_suite(const std::string& path) {
  return parse_suite(read_file(path, "suite file"), path, fs::path(path).parent_path().string());
}

std::string resolved_suite_yaml(const SuiteSpec& spec, const std::string& base_config_yaml) {
  YAML::Emitter e;
  e << YAML::Comment("The resolved suite of `gcstream suite plan` (" + spec.source + "): the base config with every value");
  e << YAML::Newline << YAML::Comment("written out; `gcstream suite plan` of this file gives the identical plan.");
  e << YAML::BeginMap;
  e << YAML::Key << "Suite" << YAML::Value << YAML::BeginMap << YAML::Key << "name" << YAML::Value << spec.name
    << YAML::Key << "seed" << YAML::Value << spec.seed << YAML::EndMap;
  e << YAML::Key << "Base" << YAML::Value << YAML::Load(base_config_yaml);
  e << YAML::Key << "Grid" << YAML::Value << YAML::Load(spec.grid_yaml);
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace gcstream::suite
