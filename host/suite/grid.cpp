#include "suite/grid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>

#include "config/subhalo_presets.h"
#include "potential/analytic.h"
#include "suite/run_naming.h"
#include "suite/suite_error.h"
#include "units.h"

namespace gcstream::suite {
namespace {

using Assignment = std::vector<std::pair<std::string, std::string>>;

// Equal as numbers when both read as numbers ("1" and "1.0"), else as text.
bool same_value(const std::string& a, const std::string& b) {
  char *ea = nullptr, *eb = nullptr;
  const double x = std::strtod(a.c_str(), &ea), y = std::strtod(b.c_str(), &eb);
  if (!a.empty() && !b.empty() && *ea == '\0' && *eb == '\0') return x == y;
  return a == b;
}

std::string value_of(const std::string& key, const Assignment& so_far, const config::RunConfig& base) {
  for (const auto& [k, v] : so_far)
    if (k == key) return v;
  const auto colon = key.find(':');
  return base.text(key.substr(0, colon), key.substr(colon + 1));
}

// Table 1's launch speeds for (model, r_p), signed (v_t > 0 prograde), ascending.
std::vector<std::string> table1_values(const std::string& model, const std::string& r_p, const std::string& where) {
  for (const auto& row : config::table1_rows()) {
    if (row.model != model || !same_value(r_p, std::to_string(row.r_p))) continue;
    std::vector<double> v;
    for (const auto& l : row.launches) {
      if (l.sense != config::Sense::Prograde) v.push_back(-l.v_t);
      if (l.sense != config::Sense::Retrograde) v.push_back(l.v_t);
    }
    std::sort(v.begin(), v.end());
    std::vector<std::string> out;
    for (double x : v) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.1f", x);
      out.push_back(buf);
    }
    return out;
  }
  throw SuiteError(where + ": Cluster:v_t: table1 has no row for Subhalo:model = " + model + ", Cluster:r_p = " + r_p +
                   " (Table 1: SCu, SCo, LCu, LCo at r_p 0.5 and 1.0)");
}

std::vector<std::string> axis_values(const GridAxis& a, const Assignment& so_far, const config::RunConfig& base) {
  if (a.per.empty()) return a.values;
  std::vector<std::string> combo;
  for (const auto& k : a.per) combo.push_back(value_of(k, so_far, base));
  if (a.table1) return table1_values(combo[0], combo[1], a.source);
  for (const auto& [keys, values] : a.table) {
    bool match = true;
    for (std::size_t i = 0; i < keys.size(); ++i) match = match && same_value(keys[i], combo[i]);
    if (match) return values;
  }
  return {};  // no list for this combination: no runs for it
}

void derive_columns(PlannedRun& r) {
  const auto& c = r.config;
  r.has_subhalo = c.has_subhalo();
  if (!r.has_subhalo) return;
  r.model = c.string("Subhalo", "model");
  r.r_p = c.real("Cluster", "r_p");
  r.v_t = c.real("Cluster", "v_t");
  const potential::Dehnen halo(c.real("Subhalo", "mass"), c.real("Subhalo", "r0"), c.real("Subhalo", "gamma"));
  r.v_circ = std::sqrt(units::G * halo.enclosed_mass(r.r_p) / r.r_p);
  r.L0_over_Lcirc = r.v_t / r.v_circ;
}

}  // namespace

config::RunConfig base_config(const SuiteSpec& spec) {
  try {
    auto cfg = config::RunConfig::from_yaml(spec.base_yaml, spec.base_source);
    for (const auto& fixed : spec.set) {
      try {
        cfg.apply_override(fixed.key + "=" + fixed.value, fixed.source + ": Set " + fixed.key);
      } catch (const config::ConfigError& e) {
        throw SuiteError(e.what());  // it names the Set line
      }
    }
    cfg.validate();
    return cfg;
  } catch (const config::ConfigError& e) {
    throw SuiteError(spec.source + ": base config" + (spec.set.empty() ? "" : " with its Set values") + ": " + e.what());
  }
}

std::vector<PlannedRun> expand_grid(const SuiteSpec& spec) {
  const config::RunConfig base = base_config(spec);
  std::vector<Assignment> combos{{}};
  for (const auto& axis : spec.grid) {
    for (const auto& k : axis.per) {
      const bool earlier = std::any_of(combos.front().begin(), combos.front().end(), [&](const auto& p) { return p.first == k; });
      const bool later = std::any_of(spec.grid.begin(), spec.grid.end(), [&](const GridAxis& a) { return a.name == k; });
      if (later && !earlier)
        throw SuiteError(axis.source + ": " + axis.name + " depends on " + k + ", which must come before it in the Grid");
    }
    std::vector<Assignment> next;
    for (const auto& c : combos)
      for (const auto& v : axis_values(axis, c, base)) {
        next.push_back(c);
        next.back().push_back({axis.name, v});
      }
    combos.swap(next);
  }
  if (combos.empty()) throw SuiteError(spec.source + ": the grid gives no runs (no dependent list matches)");

  std::vector<PlannedRun> runs;
  std::map<std::string, std::size_t> names;
  for (const auto& c : combos) {
    PlannedRun r;
    r.name = run_name(c);
    r.seed = derived_seed(spec.seed, r.name);
    if (!names.emplace(r.name, runs.size()).second)
      throw SuiteError(spec.source + ": two runs get the name " + r.name + " (repeated grid values?)");
    r.config = base;
    try {
      bool seed_in_grid = false;
      for (const auto& [k, v] : c) {
        r.config.apply_override(k + "=" + v);
        seed_in_grid = seed_in_grid || k == "Seed:value";
      }
      if (!seed_in_grid) r.config.apply_override("Seed:value=" + std::to_string(r.seed));
      else r.seed = r.config.integer("Seed", "value");
      r.config.apply_override("Output:directory=runs/" + r.name);
      r.config.validate();
    } catch (const config::ConfigError& e) {
      throw SuiteError(spec.source + ": run " + r.name + ": " + e.what());
    }
    for (const auto& [k, v] : c) {
      const auto colon = k.find(':');
      r.parameters.push_back({k, r.config.text(k.substr(0, colon), k.substr(colon + 1))});
    }
    derive_columns(r);
    runs.push_back(std::move(r));
  }
  return runs;
}

}  // namespace gcstream::suite
