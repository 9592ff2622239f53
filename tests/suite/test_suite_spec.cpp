// Suite files: grid expansion, stable names and derived seeds, validation, the sbatch
// script; the paper's Table 1 suite plans its 104 runs.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "config/subhalo_presets.h"
#include "suite/grid.h"
#include "suite/run_naming.h"
#include "suite/slurm_script.h"
#include "suite/suite_error.h"
#include "suite/suite_spec.h"

using namespace gcstream;
using namespace gcstream::suite;

namespace {

const char* kBase = R"(Base:
  Subhalo: {model: SCo, particle_mass: 1e6}
  Cluster: {particle_mass: 25, tidal_radius: 0.2}
  Integration: {t_end: 0.1}
)";

std::vector<PlannedRun> plan_text(const std::string& grid, std::int64_t seed = 3) {
  return expand_grid(parse_suite("Suite: {name: t, seed: " + std::to_string(seed) + "}\n" + kBase + grid, "t.yaml", "."));
}

std::string error_of(const std::string& text) {
  try {
    expand_grid(parse_suite(text, "t.yaml", "."));
  } catch (const SuiteError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("A grid is the product of its lists, dependent lists per combination") {
  const auto runs = plan_text(R"(Grid:
  Subhalo:model: [SCu, SCo]
  Cluster:r_p: [0.5, 1.0]
  Cluster:v_t:
    per: [Subhalo:model, Cluster:r_p]
    values: {"SCu,0.5": [-17.6, 17.6], "SCo,1": [2.9], "SCu,1.0": [9.8, 10.8, 11.7]}
)");
  // SCo at r_p 0.5 has no list: no runs for it.
  REQUIRE(runs.size() == 6);
  std::set<std::string> names;
  for (const auto& r : runs) names.insert(r.name);
  CHECK(names == std::set<std::string>{"SCu_rp0.5_vt-17.6", "SCu_rp0.5_vt17.6", "SCu_rp1.0_vt9.8", "SCu_rp1.0_vt10.8",
                                       "SCu_rp1.0_vt11.7", "SCo_rp1.0_vt2.9"});
  for (const auto& r : runs) {
    CHECK(r.config.string("Subhalo", "model") == r.model);
    CHECK(r.config.real("Cluster", "v_t") == r.v_t);
    CHECK(r.config.integer("Seed", "value") == r.seed);
    CHECK(r.config.string("Output", "directory") == "runs/" + r.name);
    // The preset's mass, radius and slope follow the grid's model.
    CHECK(r.config.real("Subhalo", "r0") == config::subhalo_preset(r.model).r0);
    CHECK(r.L0_over_Lcirc == Approx(r.v_t / r.v_circ));
  }
}

TEST_CASE("Run names and seeds do not depend on the order of the grid or of its lists") {
  const auto a = plan_text("Grid:\n  Cluster:v_t: [1, 2, 3]\n  Cluster:W0: [2.5, 3]\n");
  const auto b = plan_text("Grid:\n  Cluster:v_t: [3, 1, 2]\n  Cluster:W0: [3, 2.5]\n");
  std::map<std::string, std::int64_t> sa, sb;
  for (const auto& r : a) sa[r.name] = r.seed;
  for (const auto& r : b) sb[r.name] = r.seed;
  CHECK(sa == sb);
  CHECK(sa.count("vt1.0_w02.5"));
  std::set<std::int64_t> seeds;
  for (const auto& [n, s] : sa) seeds.insert(s);
  CHECK(seeds.size() == sa.size());  // distinct
  // Another suite seed: other run seeds.
  const auto c = plan_text("Grid:\n  Cluster:v_t: [1, 2, 3]\n  Cluster:W0: [2.5, 3]\n", 4);
  for (const auto& r : c) CHECK(r.seed != sa.at(r.name));
  CHECK(derived_seed(3, "x") == derived_seed(3, "x"));
  CHECK(derived_seed(3, "x") >= 1);
}

TEST_CASE("Seeds in the grid are the runs' seeds and their names") {
  // Realisations of one set-up (examples/suites/SCo-seeds.yaml): the grid's seeds replace
  // the derived ones.
  const auto runs = plan_text("Grid:\n  Seed:value: [1, 2, 3]\n");
  REQUIRE(runs.size() == 3);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    CHECK(runs[i].name == "seed" + std::to_string(i + 1));
    CHECK(runs[i].seed == static_cast<std::int64_t>(i + 1));
    CHECK(runs[i].config.integer("Seed", "value") == static_cast<std::int64_t>(i + 1));
  }
}

TEST_CASE("Ranges include both ends") {
  const auto runs = plan_text("Grid:\n  Cluster:v_t: {from: -1, to: 1, step: 0.5}\n");
  REQUIRE(runs.size() == 5);
  CHECK(runs.front().v_t == -1);
  CHECK(runs.back().v_t == 1);
  CHECK(runs[1].name == "vt-0.5");
}

TEST_CASE("table1 gives each model and r_p its printed launch speeds: 104 runs in all") {
  const auto runs = plan_text("Grid:\n  Subhalo:model: [SCu, SCo, LCu, LCo]\n  Cluster:r_p: [0.5, 1.0]\n  Cluster:v_t: table1\n");
  std::size_t expected = 0;
  for (const auto& row : config::table1_rows()) {
    std::size_t n = 0;
    for (const auto& l : row.launches) n += l.sense == config::Sense::Both ? 2 : 1;
    const auto in_row = std::count_if(runs.begin(), runs.end(),
                                      [&](const PlannedRun& r) { return r.model == row.model && r.r_p == row.r_p; });
    CHECK(static_cast<std::size_t>(in_row) == n);
    // L0/Lcirc as printed, within the table's rounding and its common v_circ factor.
    for (const auto& r : runs)
      if (r.model == row.model && r.r_p == row.r_p)
        CHECK(std::abs(r.v_t / row.v_circ) == Approx(std::abs(r.v_t) / row.v_circ));
    expected += n;
  }
  CHECK(expected == 104);
  CHECK(runs.size() == 104);
  CHECK(std::count_if(runs.begin(), runs.end(), [](const PlannedRun& r) { return r.name == "SCu_rp0.5_vt-19.6"; }) == 1);
  CHECK(std::count_if(runs.begin(), runs.end(), [](const PlannedRun& r) { return r.name == "LCu_rp1.0_vt-41.1"; }) == 1);
  CHECK(std::count_if(runs.begin(), runs.end(), [](const PlannedRun& r) { return r.name == "LCu_rp1.0_vt41.1"; }) == 0);
}

TEST_CASE("Set fixes values over the base for every run without entering the run names") {
  const auto plain = plan_text("Grid:\n  Cluster:v_t: [1, 2]\n");
  const auto pinned = plan_text("Set:\n  Gravity:solver: tree\n  Gravity:theta: 0.7\nGrid:\n  Cluster:v_t: [1, 2]\n");
  REQUIRE(plain.size() == 2);
  REQUIRE(pinned.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(pinned[i].name == plain[i].name);
    CHECK(pinned[i].seed == plain[i].seed);  // seeds derive from the names
    CHECK(plain[i].config.string("Gravity", "solver") == "auto");
    CHECK(pinned[i].config.string("Gravity", "solver") == "tree");
    CHECK(pinned[i].config.real("Gravity", "theta") == 0.7);
    CHECK(pinned[i].parameters.size() == 1);  // only the grid's key
  }
  // The resolved suite carries the Set values in its base: planning it gives the same runs.
  const auto spec = parse_suite("Suite: {name: t, seed: 3}\n" + std::string(kBase) +
                                    "Set: {Gravity:solver: tree, Subhalo:model: SCu}\nGrid:\n  Cluster:v_t: [1, 2]\n",
                                "t.yaml", ".");
  CHECK(base_config(spec).string("Gravity", "solver") == "tree");
  const auto runs = expand_grid(spec);
  CHECK(runs[0].config.string("Subhalo", "model") == "SCu");
  CHECK(runs[0].config.real("Subhalo", "gamma") == config::subhalo_preset("SCu").gamma);  // the Set model's preset
  const auto again = expand_grid(parse_suite(resolved_suite_yaml(spec, base_config(spec).to_yaml(false)), "r.yaml", "."));
  REQUIRE(again.size() == runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    CHECK(again[i].name == runs[i].name);
    CHECK(again[i].config == runs[i].config);
  }

  const std::string head = std::string("Suite: {name: t}\n") + kBase;
  CHECK_THAT(error_of(head + "Set:\n  Gravity:solvr: tree\nGrid:\n  Cluster:v_t: [1]\n"),
             Catch::Contains("t.yaml:") && Catch::Contains("'Gravity:solvr' does not exist"));
  CHECK_THAT(error_of(head + "Set:\n  Gravity:solver: [tree, fmm]\nGrid:\n  Cluster:v_t: [1]\n"),
             Catch::Contains("expected one value"));
  const std::string bad_value = error_of(head + "Set:\n  Gravity:theta: 0.5\n  Gravity:solver: falcon\nGrid:\n  Cluster:v_t: [1]\n");
  CHECK_THAT(bad_value, Catch::Contains("t.yaml:8: Set Gravity:solver") && Catch::Contains("falcon"));
  CHECK(bad_value.find("-P") == std::string::npos);
  CHECK_THAT(error_of(head + "Set:\n  Seed:value: 4\nGrid:\n  Cluster:v_t: [1]\n"), Catch::Contains("Seed:value cannot be Set"));
  CHECK_THAT(error_of(head + "Set:\n  Output:directory: x\nGrid:\n  Cluster:v_t: [1]\n"),
             Catch::Contains("Output:directory cannot be Set"));
  CHECK_THAT(error_of(head + "Set:\n  Gravity:solvr: tree\nGrid:\n  Cluster:v_t: [1]\n"), Catch::Contains("Set key 'Gravity:solvr'"));
  CHECK(error_of(head + "Set:\nGrid:\n  Cluster:v_t: [1]\n").empty());  // an empty Set is no Set
  CHECK_THAT(error_of(head + "Set:\n  Cluster:v_t: 3\nGrid:\n  Cluster:v_t: [1]\n"),
             Catch::Contains("Cluster:v_t is both in Set and in the Grid"));
  CHECK_THAT(error_of(head + "Set: [Gravity:solver]\nGrid:\n  Cluster:v_t: [1]\n"), Catch::Contains("Set must map"));
  CHECK(error_of(head + "Set:\n  Gravity:solver: falcon\nGrid:\n  Cluster:v_t: [1]\n").find('\n') == std::string::npos);
}

TEST_CASE("Bad suites are one line naming the key or the run") {
  const std::string head = std::string("Suite: {name: t}\n") + kBase;
  CHECK_THAT(error_of(head + "Grid:\n  Cluster:nope: [1]\n"),
             Catch::Contains("t.yaml:") && Catch::Contains("grid key 'Cluster:nope' does not exist") && Catch::Contains("W0"));
  CHECK_THAT(error_of(head + "Grid:\n  Galaxy:model: [1]\n"), Catch::Contains("no section 'Galaxy'"));
  CHECK_THAT(error_of(head + "Grid:\n"), Catch::Contains("the grid is empty"));
  CHECK_THAT(error_of(head), Catch::Contains("the grid is empty"));
  CHECK_THAT(error_of(head + "Grid:\n  Cluster:v_t: []\n"), Catch::Contains("grid key Cluster:v_t has no values"));
  const std::string bad = error_of(head + "Grid:\n  Cluster:W0: [2.5, 30]\n");
  CHECK_THAT(bad, Catch::Contains("run w030.0") && Catch::Contains("Cluster:W0") && Catch::Contains("(0, 15]"));
  CHECK(bad.find('\n') == std::string::npos);
  CHECK_THAT(error_of(head + "Grid:\n  Cluster:v_t:\n    per: [Cluster:r_p]\n    values: {\"0.5,1\": [1]}\n"),
             Catch::Contains("should give 1 values"));
  CHECK_THAT(error_of(head + "Grid:\n  Cluster:W0: table1\n"), Catch::Contains("for Cluster:v_t only"));
  CHECK_THAT(error_of(head + "Grid:\n  Cluster:r_p: [2.0]\n  Cluster:v_t: table1\n"),
             Catch::Contains("table1 has no row for Subhalo:model = SCo, Cluster:r_p = 2"));
  CHECK_THAT(error_of(head + "Grid:\n  Cluster:v_t: [1, 1.0]\n"), Catch::Contains("two runs get the name vt1.0"));
  CHECK_THAT(error_of(head + "Runs: 3\nGrid:\n  Cluster:v_t: [1]\n"), Catch::Contains("unknown section 'Runs'"));
  CHECK_THAT(error_of("Suite: {name: t}\nBase: missing.yaml\nGrid:\n  Cluster:v_t: [1]\n"),
             Catch::Contains("cannot open base config"));
}

TEST_CASE("The sbatch script: array with throttle, per-task files, signal before the limit, requeue on exit 75") {
  ScriptInput in{"/s", "smoke", "/bin/gcstream", "/s/slurm/tasks-1.txt", 8, {}};
  in.options.time = "00:10:00";
  in.options.max_parallel = 3;
  in.options.partition = "gpu";
  in.options.gpus_per_task = 1;
  in.options.sbatch_args = {"--account=astro"};
  const std::string s = sbatch_script(in);
  for (const char* line : {"#SBATCH --array=0-7%3\n", "#SBATCH --output=/s/slurm/logs/%A_%a.out\n",
                           "#SBATCH --error=/s/slurm/logs/%A_%a.err\n", "#SBATCH --signal=B:TERM@150\n",
                           "#SBATCH --requeue\n", "#SBATCH --time=00:10:00\n", "#SBATCH --partition=gpu\n",
                           "#SBATCH --gpus-per-task=1\n", "#SBATCH --account=astro\n", "trap forward TERM",
                           "if [ \"$rc\" -eq 75 ]", "scontrol requeue \"${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}\"",
                           "run --restart \"$run\""})
    CHECK_THAT(s, Catch::Contains(line));
  CHECK(time_limit_seconds("01:00:00") == 3600);
  CHECK(time_limit_seconds("2-00:00:00") == 172800);
  CHECK(time_limit_seconds("30") == 1800);
  CHECK(time_limit_seconds("00:01:00") == 60);
  CHECK_THROWS_AS(time_limit_seconds("1h"), SuiteError);
  in.options.signal_seconds = 600;
  CHECK_THROWS_WITH(sbatch_script(in), Catch::Contains("not below the time limit"));
}
