#pragma once
// Run configuration: YAML parameter files in the manner of SWIFT's (sections of
// `key: value`), checked against one typed schema. Unknown sections or keys, values of
// the wrong type and values out of range are refused with the file, the line and the
// key named; optional keys take their defaults; `-P Section:key=value` overrides go
// through the same checks. to_yaml() writes every value used (defaults included) so a
// run's used_parameters.yaml reloads to the identical configuration.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gcstream::config {

// Every configuration failure: one line that says where (file:line or the -P text),
// which key ("Section:key") and why.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class ParamType { Real, Integer, Boolean, String };
const char* type_name(ParamType t);  // "real", "integer", "boolean", "string"

// An allowed interval for a number; both ends optional, each open or closed.
struct Range {
  bool has_lo = false, lo_closed = false, has_hi = false, hi_closed = false;
  double lo = 0, hi = 0;

  static Range any() { return {}; }
  static Range gt(double a) { return {true, false, false, false, a, 0}; }
  static Range ge(double a) { return {true, true, false, false, a, 0}; }
  // (a, b], [a, b), ... as the flags say.
  static Range between(double a, bool a_closed, double b, bool b_closed) { return {true, a_closed, true, b_closed, a, b}; }

  bool contains(double x) const;
  std::string text() const;  // "> 0", ">= 0", "(0, 15]", "any"
};

// What `gcstream run --restart DIR -P ...` may do with a key (config/restart_settings.h):
// a key of the simulated system is fixed; outputs, t_end and the force solver are free;
// a key of the step hierarchy may change, and the block levels are then chosen afresh.
enum class OnRestart { fixed, free, relevel };

// One schema entry: the contract for a key in a parameter file.
struct ParamSpec {
  std::string section, key;
  ParamType type;
  std::string default_text;        // the default as a YAML scalar
  Range range;                     // Real and Integer
  std::vector<std::string> words;  // String: the allowed words (empty: any text)
  std::string unit;                // "kpc", "Msun", "Gyr", ... or "" for none
  std::string doc;                 // one line
  OnRestart on_restart = OnRestart::fixed;

  std::string name() const { return section + ":" + key; }
  std::string allowed() const;  // "(0, 15]", "DB98 | none | galpot", "true | false", "any text"
};

// The whole schema, in the order sections and keys are written out.
const std::vector<ParamSpec>& parameter_schema();
// nullptr when the section or key does not exist.
const ParamSpec* find_parameter(const std::string& section, const std::string& key);
// The section names in schema order, and one section's keys.
std::vector<std::string> schema_sections();
std::vector<std::string> schema_keys(const std::string& section);

// Where a value came from. Preset: Subhalo mass/r0/gamma filled from a named model
// (SCu, SCo, LCu, LCo) because the user did not set them.
enum class Origin { Default, User, Preset };

class RunConfig {
 public:
  // Every key at its default (no subhalo, GC on a 60 kpc circular orbit in DB98).
  RunConfig();

  // Reads a parameter file, applies the -P overrides in order, then runs the
  // cross-field checks. Throws ConfigError (missing file, malformed YAML, unknown
  // section or key, bad value, inconsistent values).
  static RunConfig load(const std::string& path, const std::vector<std::string>& overrides = {});
  // The same from YAML text; `name` stands for the file in messages.
  static RunConfig from_yaml(const std::string& text, const std::string& name,
                             const std::vector<std::string>& overrides = {});
  // The built-in run of `gcstream run` with no config; identical to examples/quick-demo.yaml.
  static RunConfig quick_demo();
  static const char* quick_demo_yaml();

  // One `Section:key=value` (the -P syntax; value read as a YAML scalar), checked like a
  // file entry; Subhalo presets are re-resolved. Cross-field checks are left to
  // validate() so that several overrides can change related keys together.
  // where names the value's origin in messages and origin records ("-P TEXT" by default;
  // a suite's Set says its file and line).
  void apply_override(const std::string& text, const std::string& where = "");
  // All of them in order, then validate().
  void apply_overrides(const std::vector<std::string>& texts);
  // Cross-field checks: HostGalaxy:model galpot needs galpot_file; Cluster:r_p > 0 with
  // a subhalo; a stellar halo needs a subhalo; something to simulate.
  void validate() const;

  // Typed accessors; asking for an unknown key or with the wrong type is a
  // programming error (std::logic_error).
  double real(const std::string& section, const std::string& key) const;
  std::int64_t integer(const std::string& section, const std::string& key) const;
  bool boolean(const std::string& section, const std::string& key) const;
  const std::string& string(const std::string& section, const std::string& key) const;
  // The value as written out ("1e8", "true", "DB98").
  const std::string& text(const std::string& section, const std::string& key) const;

  bool is_set_by_user(const std::string& section, const std::string& key) const;
  Origin origin(const std::string& section, const std::string& key) const;
  // Where a user value was set ("run.yaml:12" or "-P Cluster:W0=3"); "" otherwise.
  const std::string& where(const std::string& section, const std::string& key) const;
  // The file (or "<built-in quick demo>", ...) this configuration was read from.
  const std::string& source() const { return source_; }

  // Convenience for the driver.
  bool has_subhalo() const { return string("Subhalo", "model") != "none"; }
  bool has_host() const { return string("HostGalaxy", "model") != "none"; }

  // Every value in schema order, as YAML that load() reads back to an equal config.
  // include_docs adds a header and a comment per key (unit, doc, allowed values, and
  // whether the value is a default or from a preset).
  std::string to_yaml(bool include_docs) const;
  // ("Section:key", value text) in schema order, for snapshot headers.
  std::vector<std::pair<std::string, std::string>> flat() const;

  // Equal values (origins and source are not compared: a reloaded used_parameters.yaml
  // marks every key as set by the user).
  bool operator==(const RunConfig& other) const;
  bool operator!=(const RunConfig& other) const { return !(*this == other); }

 private:
  struct Value {
    std::string text;  // canonical text
    double real = 0;
    std::int64_t integer = 0;
    bool boolean = false;
    Origin origin = Origin::Default;
    std::string where;
  };

  void read_yaml(const std::string& text, const std::string& name);
  void resolve_presets();
  const Value& value(const std::string& section, const std::string& key, ParamType want) const;
  std::string where_or_source(std::size_t index) const;

  std::vector<Value> values_;  // parallel to parameter_schema()
  std::string source_ = "<defaults>";
};

}  // namespace gcstream::config
