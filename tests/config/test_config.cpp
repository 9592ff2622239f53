// Run configuration: the schema's defaults, the examples, -P overrides, the messages for
// bad input (file, line and key named), the used_parameters.yaml round trip, subhalo
// presets and the cross-field checks.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <tuple>
#include <vector>

#include "config/run_config.h"

using gcstream::config::ConfigError;
using gcstream::config::Origin;
using gcstream::config::RunConfig;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

const fs::path kExamples = fs::path(__FILE__).parent_path().parent_path().parent_path() / "examples";

// The ConfigError message of f(), or "" when it does not throw one.
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// A parameter file in a scratch folder, so messages name a real path.
std::string write_file(const std::string& name, const std::string& text) {
  const auto dir = fs::temp_directory_path() / "gcstream-test-config";
  fs::create_directories(dir);
  const auto path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string load_error(const std::string& name, const std::string& text) {
  const auto path = write_file(name, text);
  return error_of([&] { RunConfig::load(path); });
}

}  // namespace

TEST_CASE("defaults: every key present, valid and not set by the user", "[config]") {
  const RunConfig c;
  CHECK(c.flat().size() == gcstream::config::parameter_schema().size());
  CHECK(c.string("HostGalaxy", "model") == "DB98");
  CHECK(c.string("Subhalo", "model") == "none");
  CHECK(c.real("Subhalo", "mass") == 1e8);
  CHECK(c.real("Subhalo", "mass_fraction") == 0.995);
  CHECK(c.boolean("Cluster", "enabled"));
  CHECK(c.real("Cluster", "W0") == 2.5);
  CHECK(c.real("Cluster", "particle_mass") == 5);
  CHECK(c.real("Orbit", "radius") == 60);
  CHECK(c.integer("Orbit", "direction_seed") == 0);
  CHECK(c.real("Integration", "t_end") == 8);
  CHECK(c.integer("Integration", "levels") == 6);
  CHECK(c.real("Integration", "eta") == 0.2);
  CHECK(c.string("Gravity", "solver") == "auto");
  CHECK(c.integer("Gravity", "direct_max_particles") == 20000);
  CHECK(c.string("Output", "directory") == "gcstream-run");
  CHECK(c.real("Output", "checkpoint_interval") == 30);
  CHECK(c.string("InitialConditions", "file").empty());
  CHECK(c.integer("Seed", "value") == 1);
  for (const auto& spec : gcstream::config::parameter_schema()) {
    CHECK_FALSE(c.is_set_by_user(spec.section, spec.key));
    CHECK(!spec.doc.empty());
  }
  c.validate();
  // An empty file is the defaults.
  CHECK(RunConfig::from_yaml("", "empty.yaml") == c);
  CHECK(RunConfig::from_yaml("# only a comment\n", "empty.yaml") == c);
  // Typed accessors refuse a wrong type or key: a programming error, not a user one.
  CHECK_THROWS_AS(c.real("Cluster", "enabled"), std::logic_error);
  CHECK_THROWS_AS(c.real("Cluster", "nope"), std::logic_error);
}

TEST_CASE("the section and key names are the documented contract", "[config]") {
  using gcstream::config::schema_keys;
  CHECK(gcstream::config::schema_sections() ==
        std::vector<std::string>{"HostGalaxy", "Subhalo", "Cluster", "StellarHalo", "Orbit", "Integration", "Gravity",
                                 "Output", "InitialConditions", "Seed"});
  CHECK(schema_keys("Subhalo") ==
        std::vector<std::string>{"model", "mass", "r0", "gamma", "particle_mass", "softening", "mass_fraction",
                                 "softened_df"});
  CHECK(schema_keys("Cluster") == std::vector<std::string>{"enabled", "W0", "tidal_radius", "mass", "particle_mass",
                                                           "softening", "r_p", "v_t", "launch_direction", "softened_df"});
  CHECK(schema_keys("Integration") == std::vector<std::string>{"t_end", "dt_max", "levels", "long_levels", "eta", "long_eta", "host_orbit_criterion", "fixed_step"});
  CHECK(schema_keys("Output") == std::vector<std::string>{"directory", "snapshot_interval", "diagnostics_interval",
                                                          "checkpoint_interval", "max_run_time", "overwrite"});
}

TEST_CASE("every example loads, and quick-demo.yaml is the built-in demo", "[config]") {
  const char* names[] = {"quick-demo",  "insitu-circular", "insitu-eccentric", "SCu",          "SCo",
                         "LCu",         "LCo",             "isolated-cusp",    "isolated-core"};
  for (const auto* name : names) {
    INFO(name);
    const auto path = (kExamples / (std::string(name) + ".yaml")).string();
    REQUIRE(fs::exists(path));
    const auto c = RunConfig::load(path);
    CHECK(c.source() == path);
    CHECK(c.boolean("Cluster", "enabled"));
    CHECK(c.real("Cluster", "W0") == 2.5);
    // The paper's resolution, 5 Msun stars; the main job halves it to stay within minutes.
    CHECK(c.real("Cluster", "mass") / c.real("Cluster", "particle_mass") == (name == std::string("quick-demo") ? 5e3 : 1e4));
  }
  CHECK(RunConfig::load((kExamples / "quick-demo.yaml").string()) == RunConfig::quick_demo());

  const auto demo = RunConfig::quick_demo();
  CHECK(demo.string("HostGalaxy", "model") == "DB98");
  CHECK_FALSE(demo.has_subhalo());
  CHECK(demo.string("Gravity", "solver") == "direct");
  CHECK(demo.boolean("Integration", "fixed_step"));
  // It fills its Jacobi radius at apocentre on the eccentric in-situ orbit.
  CHECK(demo.real("Cluster", "tidal_radius") == 0.2);
  CHECK(demo.real("Orbit", "eccentricity") == 0.5);

  const auto ecc = RunConfig::load((kExamples / "insitu-eccentric.yaml").string());
  const double e = ecc.real("Orbit", "eccentricity"), r_apo = ecc.real("Orbit", "radius");
  CHECK(r_apo * (1 - e) / (1 + e) == Approx(20));
  CHECK(RunConfig::load((kExamples / "insitu-circular.yaml").string()).real("Integration", "t_end") == 8);

  struct Paper { const char* model; double r_p, v_t, mass, r0, gamma; };
  for (const auto& p : {Paper{"SCu", 0.5, -19.6, 1e8, 0.75, 1}, Paper{"SCo", 1.0, 4.9, 1e8, 0.75, 0},
                        Paper{"LCu", 1.0, 44.0, 1e9, 1.6, 1}, Paper{"LCo", 0.5, 19.6, 1e9, 1.6, 0}}) {
    INFO(p.model);
    const auto c = RunConfig::load((kExamples / (std::string(p.model) + ".yaml")).string());
    CHECK(c.string("Subhalo", "model") == p.model);
    CHECK(c.real("Cluster", "r_p") == p.r_p);
    CHECK(c.real("Cluster", "v_t") == p.v_t);
    CHECK(c.real("Subhalo", "mass") == p.mass);
    CHECK(c.real("Subhalo", "r0") == p.r0);
    CHECK(c.real("Subhalo", "gamma") == p.gamma);
    CHECK(c.origin("Subhalo", "mass") == Origin::Preset);
  }
  for (const auto& [name, gamma, v_t] : {std::tuple{"isolated-cusp", 1.0, 18.0}, std::tuple{"isolated-core", 0.0, 11.0}}) {
    INFO(name);
    const auto c = RunConfig::load((kExamples / (std::string(name) + ".yaml")).string());
    CHECK_FALSE(c.has_host());
    CHECK(c.string("Subhalo", "model") == "custom");
    CHECK(c.real("Subhalo", "mass") == 1e8);
    CHECK(c.real("Subhalo", "r0") == 0.75);
    CHECK(c.real("Subhalo", "gamma") == gamma);
    CHECK(c.real("Cluster", "r_p") == 0.5);
    CHECK(c.real("Cluster", "v_t") == v_t);
  }
}

TEST_CASE("user values are parsed, typed and recorded", "[config]") {
  const auto c = RunConfig::from_yaml(
      "Cluster:\n  W0: 3\n  enabled: yes\nOrbit:\n  radius: 4.5e1\nSeed:\n  value: 7\n"
      "InitialConditions:\n  file: \"my ics.hdf5\"\n",
      "run.yaml");
  CHECK(c.real("Cluster", "W0") == 3);
  CHECK(c.boolean("Cluster", "enabled"));
  CHECK(c.real("Orbit", "radius") == 45);
  CHECK(c.text("Orbit", "radius") == "45");
  CHECK(c.integer("Seed", "value") == 7);
  CHECK(c.string("InitialConditions", "file") == "my ics.hdf5");
  CHECK(c.is_set_by_user("Cluster", "W0"));
  CHECK(c.where("Cluster", "W0") == "run.yaml:2");
  CHECK(c.where("Orbit", "radius") == "run.yaml:5");
  CHECK_FALSE(c.is_set_by_user("Cluster", "mass"));
}

TEST_CASE("overrides (-P): same checks, errors name the override", "[config]") {
  auto c = RunConfig::load((kExamples / "SCu.yaml").string(),
                           {"Cluster:W0=3.5", "Output:directory=\"my run\"", "Integration:fixed_step=true",
                            "Seed:value = 42", "Cluster:v_t=-18.6"});
  CHECK(c.real("Cluster", "W0") == 3.5);
  CHECK(c.string("Output", "directory") == "my run");
  CHECK(c.boolean("Integration", "fixed_step"));
  CHECK(c.integer("Seed", "value") == 42);
  CHECK(c.real("Cluster", "v_t") == -18.6);
  CHECK(c.where("Cluster", "W0") == "-P Cluster:W0=3.5");

  const auto msg = error_of([&] { c.apply_override("Cluster:W0=20"); });
  CHECK_THAT(msg, Contains("-P Cluster:W0=20") && Contains("Cluster:W0") && Contains("'20'") && Contains("(0, 15]"));
  CHECK(c.real("Cluster", "W0") == 3.5);  // a refused override changes nothing
  CHECK_THAT(error_of([&] { c.apply_override("Cluster:W0=abc"); }), Contains("not a real number"));
  CHECK_THAT(error_of([&] { c.apply_override("Cluster:W0"); }), Contains("expected Section:key=value"));
  CHECK_THAT(error_of([&] { c.apply_override("Cluster:W1=3"); }),
             Contains("-P Cluster:W1=3") && Contains("unknown key Cluster:W1") && Contains("W0, tidal_radius"));
  CHECK_THAT(error_of([&] { c.apply_override("Clusters:W0=3"); }), Contains("unknown section 'Clusters'"));
  // Removed (its block steps lost energy linearly): refused like any unknown key.
  CHECK_THAT(error_of([&] { c.apply_override("Integration:eta_jerk=0.03"); }), Contains("unknown key Integration:eta_jerk"));
  CHECK_THAT(error_of([&] { c.apply_override("Gravity:solver=falcon"); }),
             Contains("Gravity:solver") && Contains("auto | direct | tree | fmm"));
  CHECK_THAT(error_of([&] { c.apply_override("Integration:levels=2.5"); }), Contains("not an integer"));
  CHECK_THAT(error_of([&] { c.apply_override("Integration:levels=[1, 2]"); }), Contains("expected a single integer"));
  CHECK_THAT(error_of([&] { c.apply_override("Integration:levels=21"); }), Contains("[0, 20]"));
  // Related keys may change together before the cross-field check.
  auto h = RunConfig();
  h.apply_overrides({"HostGalaxy:model=galpot", "HostGalaxy:galpot_file=mw.Tpot"});
  CHECK(h.string("HostGalaxy", "galpot_file") == "mw.Tpot");
}

TEST_CASE("bad files: the message names the file, the line and the key", "[config]") {
  SECTION("unknown section") {
    const auto path = write_file("unknown-section.yaml", "Cluster:\n  W0: 3\nClustr:\n  W0: 3\n");
    const auto msg = error_of([&] { RunConfig::load(path); });
    CHECK_THAT(msg, Contains(path + ":3:") && Contains("unknown section 'Clustr'") && Contains("HostGalaxy, Subhalo"));
  }
  SECTION("unknown key, with the section's valid keys") {
    const auto path = write_file("unknown-key.yaml", "# a comment\nSubhalo:\n  model: SCu\n  mas: 1e8\n");
    const auto msg = error_of([&] { RunConfig::load(path); });
    CHECK_THAT(msg, Contains(path + ":4:") && Contains("Subhalo:mas") &&
                        Contains("model, mass, r0, gamma, particle_mass, softening, mass_fraction"));
  }
  SECTION("wrong type") {
    const auto path = write_file("wrong-type.yaml", "Cluster:\n  enabled: true\n  mass: lots\n");
    const auto msg = error_of([&] { RunConfig::load(path); });
    CHECK_THAT(msg, Contains(path + ":3:") && Contains("Cluster:mass") && Contains("'lots'") &&
                        Contains("not a real number") && Contains("> 0"));
    CHECK_THAT(load_error("wrong-bool.yaml", "Output:\n  overwrite: maybe\n"),
               Contains(":2:") && Contains("Output:overwrite") && Contains("true | false"));
    CHECK_THAT(load_error("wrong-map.yaml", "Orbit:\n  radius:\n    value: 3\n"),
               Contains("Orbit:radius") && Contains("not a mapping"));
    CHECK_THAT(load_error("no-value.yaml", "Orbit:\n  radius:\n"), Contains(":2:") && Contains("no value given"));
    CHECK_THAT(load_error("nan.yaml", "Orbit:\n  radius: .nan\n"), Contains("not a real number"));
  }
  SECTION("out of range") {
    const auto path = write_file("range.yaml", "Orbit:\n  radius: 60\n  eccentricity: 1\n");
    const auto msg = error_of([&] { RunConfig::load(path); });
    CHECK_THAT(msg, Contains(path + ":3:") && Contains("Orbit:eccentricity") && Contains("'1'") && Contains("[0, 1)"));
    CHECK_THAT(load_error("range2.yaml", "Subhalo:\n  gamma: 3\n"), Contains("Subhalo:gamma") && Contains("[0, 3)"));
    CHECK_THAT(load_error("range3.yaml", "Subhalo:\n  mass_fraction: 1\n"), Contains("(0, 0.9999]"));
    CHECK_THAT(load_error("range4.yaml", "Cluster:\n  softening: -0.001\n"), Contains(">= 0"));
  }
  SECTION("malformed YAML") {
    const auto path = write_file("malformed.yaml", "Cluster:\n  W0: 3\n  mass: [1, 2\nOrbit:\n  radius: 60\n");
    const auto msg = error_of([&] { RunConfig::load(path); });
    CHECK_THAT(msg, Contains(path + ":") && Contains("malformed YAML"));
    CHECK_THAT(load_error("tabs.yaml", "Cluster:\n\tW0: 3\n"), Contains("malformed YAML") && Contains(":2:"));
    CHECK_THAT(load_error("list.yaml", "- Cluster\n- Orbit\n"), Contains("top level"));
  }
  SECTION("duplicate keys") {
    CHECK_THAT(load_error("dup.yaml", "Cluster:\n  W0: 3\n  W0: 4\n"),
               Contains(":3:") && Contains("duplicate key Cluster:W0") && Contains("line 2"));
  }
  SECTION("missing file") {
    const auto msg = error_of([] { RunConfig::load("/nonexistent/run.yaml"); });
    CHECK(msg == "cannot open config file '/nonexistent/run.yaml'");
  }
}

TEST_CASE("used_parameters.yaml reloads to the identical configuration", "[config]") {
  std::vector<RunConfig> configs{RunConfig(), RunConfig::quick_demo()};
  for (const auto* name : {"SCu", "LCo", "isolated-core", "insitu-eccentric"})
    configs.push_back(RunConfig::load((kExamples / (std::string(name) + ".yaml")).string()));
  configs.push_back(RunConfig::from_yaml("", "odd.yaml",
                                         {"Output:directory=\"dir #1: \\\"quoted\\\" \\\\ x\"",
                                          "InitialConditions:file=123", "Cluster:v_t=0.1", "Orbit:radius=1e-7",
                                          "Subhalo:model=LCu", "Subhalo:mass=3.3333333333333335e8"}));
  for (const auto& c : configs) {
    for (const bool docs : {true, false}) {
      const auto yaml = c.to_yaml(docs);
      INFO(yaml);
      const auto back = RunConfig::from_yaml(yaml, "used_parameters.yaml");
      CHECK(back == c);
      CHECK(back.flat() == c.flat());
      CHECK(back.to_yaml(false) == c.to_yaml(false));
    }
  }
  const auto& odd = configs.back();
  CHECK(odd.string("Output", "directory") == "dir #1: \"quoted\" \\ x");
  CHECK(odd.string("InitialConditions", "file") == "123");
  // Docs mark defaults and preset values.
  const auto yaml = RunConfig::load((kExamples / "SCu.yaml").string()).to_yaml(true);
  CHECK_THAT(yaml, Contains("mass: 1e8") && Contains("from preset SCu") && Contains("; default"));
}

TEST_CASE("flat() lists Section:key and value text for snapshot headers", "[config]") {
  const auto flat = RunConfig::quick_demo().flat();
  REQUIRE(flat.front().first == "HostGalaxy:model");
  CHECK(flat.front().second == "DB98");
  bool seen = false;
  for (const auto& [k, v] : flat)
    if (k == "Integration:t_end") seen = (v == "3");
  CHECK(seen);
}

TEST_CASE("subhalo presets fill mass, r0 and gamma unless set", "[config]") {
  auto c = RunConfig::from_yaml("Subhalo:\n  model: LCo\n  mass: 2e9\n", "p.yaml");
  CHECK(c.real("Subhalo", "mass") == 2e9);
  CHECK(c.origin("Subhalo", "mass") == Origin::User);
  CHECK(c.real("Subhalo", "r0") == 1.6);
  CHECK(c.real("Subhalo", "gamma") == 0);
  CHECK(c.origin("Subhalo", "r0") == Origin::Preset);
  CHECK_FALSE(c.is_set_by_user("Subhalo", "r0"));

  c.apply_override("Subhalo:model=SCu");  // re-resolved; the user's mass stays
  CHECK(c.real("Subhalo", "r0") == 0.75);
  CHECK(c.real("Subhalo", "gamma") == 1);
  CHECK(c.real("Subhalo", "mass") == 2e9);

  c.apply_override("Subhalo:model=custom");  // custom: the user's values, else the defaults
  CHECK(c.origin("Subhalo", "r0") == Origin::Default);
  CHECK(c.real("Subhalo", "r0") == 0.75);
  CHECK(c.real("Subhalo", "mass") == 2e9);

  const auto custom = RunConfig::from_yaml("Subhalo:\n  model: custom\n  r0: 2\n  gamma: 0.5\n", "c.yaml");
  CHECK(custom.real("Subhalo", "r0") == 2);
  CHECK(custom.real("Subhalo", "gamma") == 0.5);
  CHECK(custom.real("Subhalo", "mass") == 1e8);
}

TEST_CASE("cross-field checks", "[config]") {
  const auto galpot = write_file("galpot.yaml", "HostGalaxy:\n  model: galpot\n");
  CHECK_THAT(error_of([&] { RunConfig::load(galpot); }),
             Contains(galpot + ":2:") && Contains("HostGalaxy:model = galpot needs HostGalaxy:galpot_file"));
  CHECK_NOTHROW(RunConfig::load(galpot, {"HostGalaxy:galpot_file=mw.Tpot"}));

  const auto rp = write_file("rp.yaml", "Subhalo:\n  model: SCo\nCluster:\n  r_p: 0\n");
  CHECK_THAT(error_of([&] { RunConfig::load(rp); }),
             Contains(rp + ":4:") && Contains("Cluster:r_p = 0") && Contains("subhalo"));
  CHECK_NOTHROW(RunConfig::from_yaml("Cluster:\n  r_p: 0\n", "no-subhalo.yaml"));  // unused without a subhalo
  CHECK_THAT(error_of([&] { RunConfig::load(rp, {"Cluster:r_p=-1"}); }), Contains("Cluster:r_p") && Contains(">= 0"));

  CHECK_THAT(error_of([] { RunConfig::from_yaml("StellarHalo:\n  enabled: true\n", "sh.yaml"); }),
             Contains("sh.yaml:2") && Contains("StellarHalo:enabled") && Contains("needs a subhalo"));
  CHECK_NOTHROW(RunConfig::from_yaml("StellarHalo:\n  enabled: true\nSubhalo:\n  model: SCo\n", "sh.yaml"));
  CHECK_THAT(error_of([] { RunConfig::from_yaml("Cluster:\n  enabled: false\n", "empty-run.yaml"); }),
             Contains("empty-run.yaml:2") && Contains("nothing to simulate"));
  CHECK_NOTHROW(RunConfig::from_yaml("Cluster:\n  enabled: false\n", "x.yaml", {"InitialConditions:file=ics.hdf5"}));
  CHECK_THAT(error_of([] { RunConfig::from_yaml("", "x.yaml", {"Output:directory=\"\""}); }),
             Contains("-P Output:directory") && Contains("must not be empty"));
}
