#include "config/run_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "config/subhalo_presets.h"

namespace gcstream::config {

namespace {

ParamSpec real_param(const char* s, const char* k, const char* def, Range r, const char* unit, const char* doc) {
  return {s, k, ParamType::Real, def, r, {}, unit, doc};
}
ParamSpec int_param(const char* s, const char* k, const char* def, Range r, const char* doc) {
  return {s, k, ParamType::Integer, def, r, {}, "", doc};
}
ParamSpec bool_param(const char* s, const char* k, const char* def, const char* doc) {
  return {s, k, ParamType::Boolean, def, Range::any(), {}, "", doc};
}
ParamSpec word_param(const char* s, const char* k, const char* def, std::vector<std::string> w, const char* doc) {
  return {s, k, ParamType::String, def, Range::any(), std::move(w), "", doc};
}
ParamSpec text_param(const char* s, const char* k, const char* def, const char* doc) {
  return {s, k, ParamType::String, def, Range::any(), {}, "", doc};
}

ParamSpec on_restart(OnRestart rule, ParamSpec spec) {
  spec.on_restart = rule;
  return spec;
}
constexpr OnRestart free_key = OnRestart::free, relevel = OnRestart::relevel;

// The schema. Section and key names are a contract with the driver, the examples and
// the snapshot `Parameters` group: rename nothing.
std::vector<ParamSpec> make_schema() {
  const Range pos = Range::gt(0), nonneg = Range::ge(0), any = Range::any();
  return {
      word_param("HostGalaxy", "model", "DB98", {"DB98", "none", "galpot"},
            "static host field: DB98 model 1, none (isolated), or a GalPot file"),
      text_param("HostGalaxy", "galpot_file", "", "GalPot parameter file (required when model is galpot)"),

      word_param("Subhalo", "model", "none", {"none", "SCu", "SCo", "LCu", "LCo", "custom"},
            "live Dehnen subhalo: none, a paper preset, or custom (mass, r0, gamma)"),
      real_param("Subhalo", "mass", "1e8", pos, "Msun", "Dehnen mass M0 (from the preset unless set)"),
      real_param("Subhalo", "r0", "0.75", pos, "kpc", "Dehnen scale radius (from the preset unless set)"),
      real_param("Subhalo", "gamma", "1", Range::between(0, true, 3, false), "", "Dehnen inner slope: 1 cusp, 0 core"),
      real_param("Subhalo", "particle_mass", "750", pos, "Msun", "DM particle mass"),
      real_param("Subhalo", "softening", "0.02", nonneg, "kpc", "DM Plummer softening"),
      real_param("Subhalo", "mass_fraction", "0.995", Range::between(0, false, 0.9999, true), "",
           "sampled out to the radius enclosing this mass fraction"),
      bool_param("Subhalo", "softened_df", "true",
                 "speeds from the Eddington DF in the softened potential (equilibrium under the DM softening); false: "
                 "the DF of the unsoftened potential"),

      bool_param("Cluster", "enabled", "true", "include the globular cluster"),
      real_param("Cluster", "W0", "2.5", Range::between(0, false, 15, true), "", "King central potential depth"),
      real_param("Cluster", "tidal_radius", "0.1", pos, "kpc", "King tidal radius"),
      real_param("Cluster", "mass", "5e4", pos, "Msun", "GC mass"),
      real_param("Cluster", "particle_mass", "5", pos, "Msun", "star particle mass"),
      real_param("Cluster", "softening", "0.002", nonneg, "kpc", "star Plummer softening"),
      real_param("Cluster", "r_p", "0.5", nonneg, "kpc", "launch distance from the subhalo centre (> 0 with a subhalo)"),
      real_param("Cluster", "v_t", "0", any, "km/s", "tangential launch speed in the subhalo frame; > 0 prograde"),
      word_param("Cluster", "launch_direction", "random", {"random", "outward", "inward"},
                 "where in the subhalo's orbital plane the GC starts: a random direction, or on the line from the "
                 "Galactic centre through the subhalo, outside (outward) or inside (inward) it"),
      bool_param("Cluster", "softened_df", "true",
                 "speeds from the King DF in the softened potential (equilibrium under the star softening); false: the "
                 "plain King DF, as NEMO's mkking gives"),

      bool_param("StellarHalo", "enabled", "false", "extended stellar component inside the subhalo"),
      real_param("StellarHalo", "mass", "1e5", pos, "Msun", "Dehnen mass"),
      real_param("StellarHalo", "r0", "0.5", pos, "kpc", "Dehnen scale radius"),
      real_param("StellarHalo", "gamma", "0", Range::between(0, true, 3, false), "", "Dehnen inner slope"),
      real_param("StellarHalo", "particle_mass", "5", pos, "Msun", "star particle mass"),
      real_param("StellarHalo", "softening", "0.002", nonneg, "kpc", "star Plummer softening"),

      real_param("Orbit", "radius", "60", pos, "kpc", "launch (apocentre) radius in the host"),
      real_param("Orbit", "eccentricity", "0", Range::between(0, true, 1, false), "",
           "(r_apo - r_peri) / (r_apo + r_peri); 0 circular"),
      int_param("Orbit", "direction_seed", "0", nonneg, "seed of the random launch direction; 0: use Seed:value"),

      on_restart(free_key, real_param("Integration", "t_end", "8", pos, "Gyr", "simulated time")),
      on_restart(relevel, real_param("Integration", "dt_max", "1", pos, "Myr",
                 "the clock's step: t_end and the outputs fall on its multiples; the longest step unless long_levels > 0")),
      on_restart(relevel, int_param("Integration", "levels", "6", Range::between(0, true, 20, true), "block levels: dt_k = dt_max / 2^k")),
      on_restart(relevel, int_param("Integration", "long_levels", "0", Range::between(0, true, 10, true),
                 "steps up to dt_max * 2^long_levels for particles whose criteria allow; everyone synchronises at outputs and at multiples of that step")),
      on_restart(relevel, real_param("Integration", "eta", "0.2", pos, "", "step criterion dt = eta sqrt(eps / |a_self|) (GADGET: ~0.22)")),
      on_restart(relevel, real_param("Integration", "long_eta", "0.1", pos, "",
                 "a step longer than dt_max (long_levels) also needs the criterion at this eta to allow it; >= eta: the plain criterion")),
      on_restart(relevel, bool_param("Integration", "host_orbit_criterion", "true",
                 "also dt <= eta sqrt(r / |a_host|) (debris plunging through the Galactic centre)")),
      on_restart(relevel, bool_param("Integration", "fixed_step", "false", "every particle at dt_max (tests, code comparisons)")),

      on_restart(free_key, word_param("Gravity", "solver", "auto", {"auto", "direct", "tree", "fmm"},
                 "auto: direct up to direct_max_particles, else fmm (cell-cell interactions); tree: the particle-cell walk")),
      on_restart(free_key, real_param("Gravity", "fmm_theta", "1.0", Range::between(0, false, 1, true), "",
                 "fmm opening angle on the cells' extents ((b_T + b_S)/theta; 1.0 with fmm_target_theta 0.7: median force error ~1e-3, p99 ~6e-3)")),
      on_restart(free_key, real_param("Gravity", "fmm_target_theta", "0.7", Range::between(0, false, 1, true), "",
                 "fmm: a local expansion also needs b_T/d below this times (M_T/M_S)^(1/5) (its truncation at the targets, weighed by the source's mass against the target cell's); 1: fmm_theta alone for sources no heavier than the target cell")),
      on_restart(free_key, real_param("Gravity", "fmm_refit_max_fraction", "0.125", Range::between(0, true, 1, true), "",
                 "fmm: an active subset of at most this fraction of the particles refits the last tree, a larger one rebuilds it (a refit cell's particles sit off its centre by their drifts, which feeds the energy); 0: every evaluation rebuilds")),
      // The defaults are issue 18's convergence study (README): relative at theta 1.0,
      // alpha 0.02 is within the seed scatter of theta 0.5 on SCo, 13% faster than the
      // earlier geometric theta 0.9 and with 0.6x its median force error.
      on_restart(free_key, real_param("Gravity", "theta", "1.0", Range::between(0, true, 1, true), "",
                 "tree opening angle on the cell side (l/theta; with the relative criterion its guard)")),
      on_restart(free_key, word_param("Gravity", "opening", "relative", {"geometric", "relative"},
                 "tree: relative: G M l^2 / d^4 <= alpha |a_old| too (GADGET; theta the guard), or geometric: theta alone")),
      on_restart(free_key, real_param("Gravity", "alpha", "0.02", pos, "",
                 "relative opening tolerance on the previous acceleration (GADGET's ErrTolForceAcc; 0.02: median force "
                 "error ~3e-4)")),
      on_restart(free_key, int_param("Gravity", "direct_max_particles", "20000", Range::ge(1), "largest N for the direct solver under auto")),

      text_param("Output", "directory", "gcstream-run", "run directory (snapshots, diagnostics, checkpoints, logs)"),
      on_restart(free_key, real_param("Output", "snapshot_interval", "0.5", pos, "Gyr", "time between snapshots")),
      on_restart(free_key, real_param("Output", "diagnostics_interval", "10", pos, "Myr", "time between diagnostics rows")),
      on_restart(free_key, real_param("Output", "checkpoint_interval", "30", pos, "minutes", "wall-clock time between checkpoints")),
      on_restart(free_key, real_param("Output", "max_run_time", "0", nonneg, "hours",
                 "wall-clock limit of one invocation (SWIFT's): stop with a checkpoint; 0: none")),
      on_restart(free_key, bool_param("Output", "overwrite", "false", "allow writing into an existing run directory")),

      text_param("InitialConditions", "file", "", "GADGET-layout HDF5 snapshot to start from instead of generated ICs"),

      int_param("Seed", "value", "1", nonneg, "seed of every random draw"),
  };
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : sep) + s;
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The shortest decimal text that reads back to the same double, written as users
// write it: fixed notation for 1e-4 <= |x| < 1e5 ("20", "0.002", "50000"), else a
// plain exponent ("1e8", "1e-7", not "1e+08").
std::string format_real(double x) {
  char buf[64];
  int p = 1;
  for (; p < 17; ++p) {
    std::snprintf(buf, sizeof buf, "%.*e", p - 1, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  std::snprintf(buf, sizeof buf, "%.*e", p - 1, x);
  std::string s = buf;
  const auto e = s.find('e');
  const int exp10 = std::atoi(s.c_str() + e + 1);
  if (x == 0 || (exp10 >= -4 && exp10 < 5)) {
    std::snprintf(buf, sizeof buf, "%.*f", std::max(0, p - 1 - exp10), x);
    return buf;
  }
  std::string mant = s.substr(0, e);
  if (mant.find('.') != std::string::npos) {  // "1.50" cannot happen (p is minimal), but be safe
    mant.erase(mant.find_last_not_of('0') + 1);
    if (mant.back() == '.') mant.pop_back();
  }
  return mant + "e" + std::to_string(exp10);
}

// Parses one scalar for `spec` into its canonical text and typed value; returns "" or
// the reason it is refused ("not a real number", "out of range").
std::string parse_value(const ParamSpec& spec, const std::string& scalar, bool is_null, std::string& canonical,
                        double& r, std::int64_t& i, bool& b) {
  if (is_null && spec.type != ParamType::String) return "no value given";
  switch (spec.type) {
    case ParamType::Real: {
      // Decimal notation only: strtod alone would also take "inf", "nan" and hex.
      if (scalar.empty() || scalar.find_first_not_of("0123456789+-.eE") != std::string::npos) return "not a real number";
      char* end = nullptr;
      errno = 0;
      r = std::strtod(scalar.c_str(), &end);
      if (*end != '\0' || errno == ERANGE || !std::isfinite(r)) return "not a real number";
      if (!spec.range.contains(r)) return "out of range";
      canonical = format_real(r);
      return "";
    }
    case ParamType::Integer: {
      const auto digits = scalar.find_first_not_of("+-");
      if (scalar.empty() || digits > 1 || digits == std::string::npos ||
          scalar.find_first_not_of("0123456789", digits) != std::string::npos)
        return "not an integer";
      char* end = nullptr;
      errno = 0;
      const long long v = std::strtoll(scalar.c_str(), &end, 10);
      if (*end != '\0' || errno == ERANGE) return "not an integer";
      if (!spec.range.contains(static_cast<double>(v))) return "out of range";
      i = v;
      canonical = std::to_string(v);
      return "";
    }
    case ParamType::Boolean: {
      // yaml-cpp's own boolean spellings.
      static const std::set<std::string> yes{"true", "yes", "on", "y"}, no{"false", "no", "off", "n"};
      const auto l = lower(scalar);
      if (yes.count(l)) b = true;
      else if (no.count(l)) b = false;
      else return "not a boolean";
      canonical = b ? "true" : "false";
      return "";
    }
    case ParamType::String: {
      const std::string s = is_null ? "" : scalar;
      if (!spec.words.empty() && std::find(spec.words.begin(), spec.words.end(), s) == spec.words.end())
        return "not an allowed value";
      canonical = s;
      return "";
    }
  }
  return "unknown type";
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += std::string("\\") + c;
    else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned char>(c));
      out += buf;
    } else out += c;
  }
  return out + "\"";
}

std::size_t index_of(const std::string& section, const std::string& key) {
  const auto& s = parameter_schema();
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s[i].section == section && s[i].key == key) return i;
  return s.size();
}

std::string line_of(const std::string& name, const YAML::Mark& m) {
  return m.line >= 0 ? name + ":" + std::to_string(m.line + 1) : name;  // yaml-cpp lines are 0-based
}

std::string unknown_key_message(const std::string& section, const std::string& key) {
  return "unknown key " + section + ":" + key + " (valid keys of " + section + ": " + join(schema_keys(section), ", ") +
         ")";
}

std::string unknown_section_message(const std::string& section) {
  return "unknown section '" + section + "' (valid sections: " + join(schema_sections(), ", ") + ")";
}

bool is_preset(const std::string& model) { return model != "none" && model != "custom"; }

const char* kQuickDemoYaml = R"(# The main job: the built-in run of `gcstream run` with no config (the README's first command).
# An in-situ globular cluster that fills its Jacobi radius at apocentre, King (1966) W0 = 2.5,
# 5e4 Msun in 5000 stars of 10 Msun, r_t = 0.2 kpc (r_J = 0.22 kpc at 60 kpc), on the orbit of
# insitu-eccentric.yaml (apocentre 60 kpc, pericentre 20 kpc, where r_J is ~0.1 kpc) in the DB98
# model-1 Milky Way; no subhalo. Every pericentre strips it: within 3 Gyr about half of its stars
# form a narrow, cold stream beside the bound remnant. (The paper's denser GC, r_t = 0.1 kpc,
# keeps 95% of its stars on this orbit for 8 Gyr: insitu-eccentric.yaml.) Fixed 1 Myr steps
# (1/40 of the dynamical time sqrt(r_h^3 / (G M / 2)) at the half-mass radius, 56 pc) and
# direct summation: 3000 steps of 2.5e7 pair interactions.
HostGalaxy:
  model: DB98
Subhalo:
  model: none
Cluster:
  enabled: true
  W0: 2.5
  tidal_radius: 0.2
  mass: 5e4
  particle_mass: 10
  softening: 0.002
Orbit:
  radius: 60
  eccentricity: 0.5
Integration:
  t_end: 3
  dt_max: 1
  fixed_step: true
Gravity:
  solver: direct
Output:
  directory: gcstream-demo
  snapshot_interval: 0.25
  diagnostics_interval: 10
Seed:
  value: 1
)";

}  // namespace

const char* type_name(ParamType t) {
  switch (t) {
    case ParamType::Real: return "real";
    case ParamType::Integer: return "integer";
    case ParamType::Boolean: return "boolean";
    case ParamType::String: return "string";
  }
  return "?";
}

bool Range::contains(double x) const {
  if (has_lo && (lo_closed ? x < lo : x <= lo)) return false;
  if (has_hi && (hi_closed ? x > hi : x >= hi)) return false;
  return true;
}

std::string Range::text() const {
  if (!has_lo && !has_hi) return "any";
  if (!has_hi) return std::string(lo_closed ? ">= " : "> ") + format_real(lo);
  if (!has_lo) return std::string(hi_closed ? "<= " : "< ") + format_real(hi);
  return std::string(lo_closed ? "[" : "(") + format_real(lo) + ", " + format_real(hi) + (hi_closed ? "]" : ")");
}

std::string ParamSpec::allowed() const {
  switch (type) {
    case ParamType::Real: return range.has_lo || range.has_hi ? "a real number " + range.text() : "a real number";
    case ParamType::Integer: return range.has_lo || range.has_hi ? "an integer " + range.text() : "an integer";
    case ParamType::Boolean: return "true | false";
    case ParamType::String: return words.empty() ? "any text" : join(words, " | ");
  }
  return "";
}

const std::vector<ParamSpec>& parameter_schema() {
  static const std::vector<ParamSpec> schema = make_schema();
  return schema;
}

const ParamSpec* find_parameter(const std::string& section, const std::string& key) {
  const auto i = index_of(section, key);
  return i < parameter_schema().size() ? &parameter_schema()[i] : nullptr;
}

std::vector<std::string> schema_sections() {
  std::vector<std::string> out;
  for (const auto& p : parameter_schema())
    if (std::find(out.begin(), out.end(), p.section) == out.end()) out.push_back(p.section);
  return out;
}

std::vector<std::string> schema_keys(const std::string& section) {
  std::vector<std::string> out;
  for (const auto& p : parameter_schema())
    if (p.section == section) out.push_back(p.key);
  return out;
}

// ---------------------------------------------------------------------------------------

RunConfig::RunConfig() {
  for (const auto& spec : parameter_schema()) {
    Value v;
    const auto why = parse_value(spec, spec.default_text, false, v.text, v.real, v.integer, v.boolean);
    if (!why.empty()) throw std::logic_error("schema default of " + spec.name() + " is invalid: " + why);
    values_.push_back(v);
  }
}

RunConfig RunConfig::load(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("cannot open config file '" + path + "'");
  std::ostringstream buf;
  buf << in.rdbuf();
  return from_yaml(buf.str(), path, overrides);
}

RunConfig RunConfig::from_yaml(const std::string& text, const std::string& name,
                               const std::vector<std::string>& overrides) {
  RunConfig c;
  c.source_ = name;
  c.read_yaml(text, name);
  c.apply_overrides(overrides);
  return c;
}

const char* RunConfig::quick_demo_yaml() { return kQuickDemoYaml; }

RunConfig RunConfig::quick_demo() { return from_yaml(kQuickDemoYaml, "<built-in quick demo>"); }

void RunConfig::read_yaml(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(line_of(name, e.mark) + ": malformed YAML: " + e.msg);
  }
  if (root.IsNull()) {  // an empty file: every default
    resolve_presets();
    return;
  }
  if (!root.IsMap()) throw ConfigError(line_of(name, root.Mark()) + ": expected sections such as 'Cluster:' at the top level");

  std::map<std::string, int> seen_sections;  // name -> 1-based line, to refuse duplicates
  for (const auto& sec : root) {
    const std::string section = sec.first.IsScalar() ? sec.first.Scalar() : "?";
    const auto at = line_of(name, sec.first.Mark());
    if (schema_keys(section).empty()) throw ConfigError(at + ": " + unknown_section_message(section));
    if (!seen_sections.emplace(section, sec.first.Mark().line + 1).second)
      throw ConfigError(at + ": duplicate section '" + section + "' (first at line " +
                        std::to_string(seen_sections[section]) + ")");
    if (sec.second.IsNull()) continue;  // "StellarHalo:" with nothing under it
    if (!sec.second.IsMap())
      throw ConfigError(at + ": section '" + section + "' must hold 'key: value' lines (valid keys of " + section +
                        ": " + join(schema_keys(section), ", ") + ")");

    std::map<std::string, int> seen_keys;
    for (const auto& kv : sec.second) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
      const auto key_at = line_of(name, kv.first.Mark());
      const auto i = index_of(section, key);
      if (i == parameter_schema().size()) throw ConfigError(key_at + ": " + unknown_key_message(section, key));
      const auto& spec = parameter_schema()[i];
      if (!seen_keys.emplace(key, kv.first.Mark().line + 1).second)
        throw ConfigError(key_at + ": duplicate key " + spec.name() + " (first at line " +
                          std::to_string(seen_keys[key]) + ")");
      const auto& node = kv.second;
      // A null value has no line of its own (yaml-cpp marks the next token): use the key's.
      const auto at_value = node.IsNull() ? key_at : line_of(name, node.Mark());
      if (!node.IsScalar() && !node.IsNull())
        throw ConfigError(at_value + ": " + spec.name() + ": expected a single " + type_name(spec.type) +
                          " value, not a " + (node.IsMap() ? "mapping" : "list") + " (allowed: " + spec.allowed() + ")");
      Value v;
      const std::string scalar = node.IsScalar() ? node.Scalar() : "";
      const auto why = parse_value(spec, scalar, node.IsNull(), v.text, v.real, v.integer, v.boolean);
      if (!why.empty())
        throw ConfigError(at_value + ": " + spec.name() + " = '" + scalar + "': " + why + " (allowed: " +
                          spec.allowed() + ")");
      v.origin = Origin::User;
      v.where = key_at;
      values_[i] = v;
    }
  }
  resolve_presets();
}

void RunConfig::apply_override(const std::string& text, const std::string& origin) {
  const std::string where = origin.empty() ? "-P " + text : origin;
  const auto eq = text.find('=');
  const auto colon = text.find(':');
  if (eq == std::string::npos || colon == std::string::npos || colon > eq)
    throw ConfigError(where + ": expected Section:key=value");
  const auto section = trim(text.substr(0, colon));
  const auto key = trim(text.substr(colon + 1, eq - colon - 1));
  const auto raw = trim(text.substr(eq + 1));
  if (schema_keys(section).empty()) throw ConfigError(where + ": " + unknown_section_message(section));
  const auto i = index_of(section, key);
  if (i == parameter_schema().size()) throw ConfigError(where + ": " + unknown_key_message(section, key));
  const auto& spec = parameter_schema()[i];

  // The value is a YAML scalar, as in a file ("1e8", "true", "\"my dir\"").
  YAML::Node node;
  try {
    node = YAML::Load(raw);
  } catch (const YAML::Exception& e) {
    throw ConfigError(where + ": " + spec.name() + ": malformed YAML value: " + e.msg);
  }
  if (!node.IsScalar() && !node.IsNull())
    throw ConfigError(where + ": " + spec.name() + ": expected a single " + type_name(spec.type) + " value (allowed: " +
                      spec.allowed() + ")");
  Value v;
  const std::string scalar = node.IsScalar() ? node.Scalar() : "";
  const auto why = parse_value(spec, scalar, node.IsNull(), v.text, v.real, v.integer, v.boolean);
  if (!why.empty())
    throw ConfigError(where + ": " + spec.name() + " = '" + scalar + "': " + why + " (allowed: " + spec.allowed() + ")");
  v.origin = Origin::User;
  v.where = where;
  values_[i] = v;
  resolve_presets();
}

void RunConfig::apply_overrides(const std::vector<std::string>& texts) {
  for (const auto& t : texts) apply_override(t);
  validate();
}

// A named subhalo model fills mass, r0 and gamma the user did not set; otherwise they
// fall back to their defaults (so changing the model by -P re-resolves them).
void RunConfig::resolve_presets() {
  const auto& model = values_[index_of("Subhalo", "model")].text;
  const config::SubhaloPreset* preset = is_preset(model) ? &config::subhalo_preset(model) : nullptr;
  const std::pair<const char*, double> fields[] = {
      {"mass", preset ? preset->M0 : 0}, {"r0", preset ? preset->r0 : 0}, {"gamma", preset ? preset->gamma : 0}};
  for (const auto& [key, preset_value] : fields) {
    const auto i = index_of("Subhalo", key);
    auto& v = values_[i];
    if (v.origin == Origin::User) continue;
    const auto& spec = parameter_schema()[i];
    if (preset) {
      v.real = preset_value;
      v.text = format_real(preset_value);
      v.origin = Origin::Preset;
    } else {
      parse_value(spec, spec.default_text, false, v.text, v.real, v.integer, v.boolean);
      v.origin = Origin::Default;
    }
    v.where.clear();
  }
}

std::string RunConfig::where_or_source(std::size_t index) const {
  return values_[index].where.empty() ? source_ : values_[index].where;
}

void RunConfig::validate() const {
  const auto at = [&](const char* s, const char* k) { return where_or_source(index_of(s, k)); };
  if (string("HostGalaxy", "model") == "galpot" && string("HostGalaxy", "galpot_file").empty())
    throw ConfigError(at("HostGalaxy", "model") +
                      ": HostGalaxy:model = galpot needs HostGalaxy:galpot_file (a GalPot parameter file)");
  if (has_subhalo() && boolean("Cluster", "enabled") && real("Cluster", "r_p") <= 0)
    throw ConfigError(at("Cluster", "r_p") + ": Cluster:r_p = " + text("Cluster", "r_p") +
                      ": must be > 0 when a subhalo is present (Subhalo:model = " + string("Subhalo", "model") + ")");
  if (boolean("StellarHalo", "enabled") && !has_subhalo())
    throw ConfigError(at("StellarHalo", "enabled") +
                      ": StellarHalo:enabled = true needs a subhalo to sit in (Subhalo:model is none)");
  if (string("Output", "directory").empty())
    throw ConfigError(at("Output", "directory") + ": Output:directory must not be empty");
  if (!boolean("Cluster", "enabled") && !has_subhalo() && string("InitialConditions", "file").empty())
    throw ConfigError(at("Cluster", "enabled") +
                      ": nothing to simulate: Cluster:enabled = false, Subhalo:model = none and no InitialConditions:file");
}

// ---------------------------------------------------------------------------------------

const RunConfig::Value& RunConfig::value(const std::string& section, const std::string& key, ParamType want) const {
  const auto i = index_of(section, key);
  if (i == parameter_schema().size()) throw std::logic_error("no config key " + section + ":" + key);
  if (parameter_schema()[i].type != want)
    throw std::logic_error("config key " + section + ":" + key + " is a " + type_name(parameter_schema()[i].type) +
                           ", not a " + type_name(want));
  return values_[i];
}

double RunConfig::real(const std::string& section, const std::string& key) const {
  return value(section, key, ParamType::Real).real;
}
std::int64_t RunConfig::integer(const std::string& section, const std::string& key) const {
  return value(section, key, ParamType::Integer).integer;
}
bool RunConfig::boolean(const std::string& section, const std::string& key) const {
  return value(section, key, ParamType::Boolean).boolean;
}
const std::string& RunConfig::string(const std::string& section, const std::string& key) const {
  return value(section, key, ParamType::String).text;
}

const std::string& RunConfig::text(const std::string& section, const std::string& key) const {
  const auto i = index_of(section, key);
  if (i == parameter_schema().size()) throw std::logic_error("no config key " + section + ":" + key);
  return values_[i].text;
}

Origin RunConfig::origin(const std::string& section, const std::string& key) const {
  const auto i = index_of(section, key);
  if (i == parameter_schema().size()) throw std::logic_error("no config key " + section + ":" + key);
  return values_[i].origin;
}

bool RunConfig::is_set_by_user(const std::string& section, const std::string& key) const {
  return origin(section, key) == Origin::User;
}

const std::string& RunConfig::where(const std::string& section, const std::string& key) const {
  const auto i = index_of(section, key);
  if (i == parameter_schema().size()) throw std::logic_error("no config key " + section + ":" + key);
  return values_[i].where;
}

std::string RunConfig::to_yaml(bool include_docs) const {
  std::ostringstream out;
  if (include_docs)
    out << "# gcstream run parameters: every value used, defaults included.\n"
        << "# Read from: " << source_ << "\n"
        << "# Repeat the run with: gcstream run used_parameters.yaml\n";
  const auto& schema = parameter_schema();
  std::string section;
  for (std::size_t i = 0; i < schema.size(); ++i) {
    const auto& spec = schema[i];
    const auto& v = values_[i];
    if (spec.section != section) {
      section = spec.section;
      out << section << ":\n";
    }
    // Free text is always quoted (paths may look like numbers or hold '#').
    const std::string value = spec.type == ParamType::String && spec.words.empty() ? quoted(v.text) : v.text;
    std::string line = "  " + spec.key + ": " + value;
    if (include_docs) {
      line.resize(std::max<std::size_t>(line.size() + 1, 32), ' ');
      line += "# " + spec.doc;
      if (!spec.unit.empty()) line += " [" + spec.unit + "]";
      line += "; " + spec.allowed();
      if (v.origin == Origin::Default) line += "; default";
      if (v.origin == Origin::Preset) line += "; from preset " + string("Subhalo", "model");
    }
    out << line << "\n";
  }
  return out.str();
}

std::vector<std::pair<std::string, std::string>> RunConfig::flat() const {
  std::vector<std::pair<std::string, std::string>> out;
  const auto& schema = parameter_schema();
  for (std::size_t i = 0; i < schema.size(); ++i) out.emplace_back(schema[i].name(), values_[i].text);
  return out;
}

bool RunConfig::operator==(const RunConfig& other) const {
  for (std::size_t i = 0; i < values_.size(); ++i) {
    const auto &a = values_[i], &b = other.values_[i];
    if (a.text != b.text || a.real != b.real || a.integer != b.integer || a.boolean != b.boolean) return false;
  }
  return true;
}

}  // namespace gcstream::config
