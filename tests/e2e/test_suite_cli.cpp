// gcstream suite plan/status/submit without running anything: the paper's 104 runs,
// a plan that is a no-op when repeated, bad input that leaves DIR as it was, the sbatch
// script of a dry run, sbatch missing.
#include <catch2/catch.hpp>

#include <cmath>

#include "config/run_config.h"
#include "config/subhalo_presets.h"
#include "e2e/suite_support.h"

namespace {

const std::string kSmoke = std::string(GCSTREAM_SOURCE_DIR) + "/examples/suites/smoke.yaml";

fs::path write_suite(const std::string& name, const std::string& text) {
  const fs::path p = fresh_dir(name + "-file");
  fs::create_directories(p);
  std::ofstream(p / "suite.yaml") << text;
  return p / "suite.yaml";
}

const std::string kHead = "Suite: {name: bad}\nBase: " + std::string(GCSTREAM_SOURCE_DIR) + "/examples/SCo.yaml\n";

// One line on stderr, exit 1.
void expect_refused(const Result& r, const std::string& text) {
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains(text));
  CHECK(lines(r.err) == 1);
}

}  // namespace

TEST_CASE("every suite shipped in examples/suites plans, each run config valid") {
  std::size_t suites = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(GCSTREAM_SOURCE_DIR) / "examples" / "suites")) {
    if (entry.path().extension() != ".yaml") continue;
    const fs::path dir = fresh_dir("shipped-" + entry.path().stem().string());
    const auto r = run_gcstream("suite plan " + entry.path().string() + " --out " + dir.string());
    INFO(entry.path().filename().string() << ": " << r.err);
    CHECK(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("planned"));
    ++suites;
  }
  CHECK(suites >= 5);
}

TEST_CASE("the campaign suites plan paper-table1.yaml's runs: the same names, seeds and grid values") {
  const std::string suites = std::string(GCSTREAM_SOURCE_DIR) + "/examples/suites/";
  const fs::path table1_dir = fresh_dir("campaign-table1");
  REQUIRE(run_gcstream("suite plan " + suites + "paper-table1.yaml --out " + table1_dir.string()).status == 0);
  const auto table1 = by_name(status_json(table1_dir));
  for (const auto& [file, count] : {std::pair<std::string, std::size_t>{"small-subhalos.yaml", 45}, {"large-LCo.yaml", 6},
                                   {"large-LCu.yaml", 6}}) {
    const fs::path dir = fresh_dir("campaign-" + file);
    REQUIRE(run_gcstream("suite plan " + suites + file + " --out " + dir.string()).status == 0);
    const auto runs = by_name(status_json(dir));
    CHECK(runs.size() == count);
    for (const auto& [name, run] : runs) {
      INFO(file << ": " << name);
      REQUIRE(table1.count(name) == 1);
      for (const char* key : {"seed", "Subhalo:model", "Cluster:r_p", "Cluster:v_t"}) CHECK(run.at(key) == table1.at(name).at(key));
    }
  }
}

TEST_CASE("suite plan of paper-table1.yaml: Table 1's 104 runs, every config valid, listed by suite status") {
  const fs::path dir = fresh_dir("table1");
  const auto r = run_gcstream("suite plan " + std::string(GCSTREAM_SOURCE_DIR) + "/examples/suites/paper-table1.yaml --out " + dir.string());
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("planned 104 runs"));
  const auto runs = by_name(status_json(dir));
  REQUIRE(runs.size() == 104);
  std::size_t matched = 0;
  for (const auto& row : gcstream::config::table1_rows())
    for (const auto& l : row.launches)
      for (int sign : {-1, 1}) {
        if ((sign < 0 && l.sense == gcstream::config::Sense::Prograde) || (sign > 0 && l.sense == gcstream::config::Sense::Retrograde))
          continue;
        char name[64];
        std::snprintf(name, sizeof name, "%s_rp%.1f_vt%.1f", row.model.c_str(), row.r_p, sign * l.v_t);
        INFO(name);
        REQUIRE(runs.count(name));
        const auto& j = runs.at(name);
        CHECK(j["state"] == "pending");
        CHECK(j["model"] == row.model);
        CHECK(j["r_p"].get<double>() == row.r_p);
        CHECK(j["v_t"].get<double>() == Approx(sign * l.v_t));
        CHECK(j["Cluster:v_t"].get<double>() == Approx(sign * l.v_t));
        // The printed L0/Lcirc (0.1 precision, over v_circ printed 2% low: gcstream table1).
        CHECK(std::abs(std::abs(j["L0_over_Lcirc"].get<double>()) - l.L0_over_Lcirc) < 0.1);
        // Every config is a valid run config with the derived seed.
        const auto cfg = gcstream::config::RunConfig::load((dir / "runs" / name / "config.yaml").string());
        CHECK(cfg.string("Subhalo", "model") == row.model);
        CHECK(cfg.integer("Seed", "value") == j["seed"].get<std::int64_t>());
        ++matched;
      }
  CHECK(matched == 104);
  // Planning it again, or its resolved suite.yaml, is a no-op.
  const std::string manifest = read_text(dir / "manifest.json");
  for (const std::string& src : {std::string(GCSTREAM_SOURCE_DIR) + "/examples/suites/paper-table1.yaml", (dir / "suite.yaml").string()}) {
    const auto again = run_gcstream("suite plan " + src + " --out " + dir.string());
    CHECK(again.status == 0);
    CHECK_THAT(again.out, Catch::Contains("already holds this plan (104 runs)"));
  }
  CHECK(read_text(dir / "manifest.json") == manifest);
  // The real subset (SCo-rp1.yaml): four of these runs, with the same names and seeds.
  const fs::path subset = fresh_dir("SCo-rp1");
  REQUIRE(run_gcstream("suite plan " + std::string(GCSTREAM_SOURCE_DIR) + "/examples/suites/SCo-rp1.yaml --out " + subset.string()).status == 0);
  const auto four = by_name(status_json(subset));
  CHECK(four.size() == 4);
  for (const char* name : {"SCo_rp1.0_vt-4.9", "SCo_rp1.0_vt-2.9", "SCo_rp1.0_vt2.9", "SCo_rp1.0_vt4.9"}) {
    INFO(name);
    REQUIRE(four.count(name));
    CHECK(four.at(name)["seed"] == runs.at(name)["seed"]);
    CHECK(read_text(subset / "runs" / name / "config.yaml") == read_text(dir / "runs" / name / "config.yaml"));
  }
  fs::remove_all(subset);
  fs::remove_all(dir);
}

TEST_CASE("suite plan refuses bad suites with one line and writes nothing") {
  const fs::path dir = fresh_dir("bad");
  expect_refused(run_gcstream("suite plan " + write_suite("nokey", kHead + "Grid:\n  Cluster:mass_ratio: [1, 2]\n").string() +
                          " --out " + dir.string()),
                 "grid key 'Cluster:mass_ratio' does not exist");
  expect_refused(run_gcstream("suite plan " + write_suite("empty", kHead + "Grid: {}\n").string() + " --out " + dir.string()),
                 "the grid is empty");
  expect_refused(run_gcstream("suite plan " + write_suite("range", kHead + "Grid:\n  Cluster:W0: [2.5, 3, 20]\n").string() +
                          " --out " + dir.string()),
                 "run w020.0: -P Cluster:W0=20: Cluster:W0 = '20'");
  CHECK_FALSE(fs::exists(dir));
  for (const char* name : {"nokey", "empty", "range"}) fs::remove_all(fresh_dir(std::string(name) + "-file"));
}

TEST_CASE("a typo in an inline Base names the suite file's own line") {
  const fs::path dir = fresh_dir("base-typo");
  // The misspelt key is on line 9 of the file (line 6 of the Base block).
  const std::string suite = "Suite:\n  name: typo\n  seed: 1\nBase:\n  HostGalaxy:\n    model: DB98\n"
                            "  # a comment line\n  Output:\n    snapshot_intervall: 0.5\nGrid:\n  Cluster:v_t: [1, 2]\n";
  const fs::path file = write_suite("typo", suite);
  expect_refused(run_gcstream("suite plan " + file.string() + " --out " + dir.string()),
                 file.filename().string() + ":9: unknown key Output:snapshot_intervall");
  // A flow-style Base on its key's line keeps naming the Base itself.
  const fs::path flow = write_suite("flow", "Suite: {name: flow}\nBase: {Output: {snapshot_intervall: 0.5}}\n"
                                            "Grid:\n  Cluster:v_t: [1, 2]\n");
  expect_refused(run_gcstream("suite plan " + flow.string() + " --out " + dir.string()), ":Base:");
  CHECK_FALSE(fs::exists(dir));
}

TEST_CASE("An existing suite directory planned from another suite is refused and kept") {
  const fs::path dir = fresh_dir("other");
  REQUIRE(run_gcstream("suite plan " + kSmoke + " --out " + dir.string()).status == 0);
  std::ofstream(dir / "runs" / "SCu_rp0.5_vt19.6" / "marker.txt") << "an output";
  const std::string manifest = read_text(dir / "manifest.json"), config = read_text(dir / "runs" / "SCu_rp0.5_vt19.6" / "config.yaml");
  const auto other = write_suite("other", kHead + "Grid:\n  Cluster:v_t: [1, 2]\n");
  expect_refused(run_gcstream("suite plan " + other.string() + " --out " + dir.string()), "was planned from a different suite");
  CHECK(read_text(dir / "manifest.json") == manifest);
  CHECK(read_text(dir / "runs" / "SCu_rp0.5_vt19.6" / "config.yaml") == config);
  // A folder that is not a suite is refused too.
  expect_refused(run_gcstream("suite plan " + kSmoke + " --out " + (dir / "runs").string()), "is not a planned suite");
  // --overwrite replaces the plan and moves the changed run that had outputs aside.
  const auto over = run_gcstream("suite plan " + other.string() + " --out " + dir.string() + " --overwrite");
  REQUIRE(over.status == 0);
  CHECK_THAT(over.out, Catch::Contains("1 changed run directories moved to replaced/"));
  bool kept = false;
  for (const auto& e : fs::directory_iterator(dir / "replaced")) kept = kept || fs::exists(e.path() / "marker.txt");
  CHECK(kept);
  CHECK(by_name(status_json(dir)).size() == 2);
  // The smoke runs without outputs are gone from runs/, which holds the new plan's runs alone.
  std::size_t run_dirs = 0;
  for (const auto& e : fs::directory_iterator(dir / "runs")) run_dirs += e.is_directory();
  CHECK(run_dirs == 2);
  fs::remove_all(dir);
  fs::remove_all(other.parent_path());
}

TEST_CASE("suite submit --dry-run writes the array script, and without sbatch submit is one line and DIR is kept") {
  const fs::path dir = fresh_dir("dry");
  REQUIRE(run_gcstream("suite plan " + kSmoke + " --out " + dir.string()).status == 0);
  const auto dry = run_gcstream("suite submit " + dir.string() + " --scheduler slurm --time 02:00:00 --max-parallel 3 --dry-run");
  REQUIRE(dry.status == 0);
  const std::string script = read_text(dir / "slurm" / "array.sbatch");
  CHECK_THAT(script, Catch::Contains("#SBATCH --array=0-7%3") && Catch::Contains("#SBATCH --signal=B:TERM@300") &&
                         Catch::Contains("#SBATCH --requeue") && Catch::Contains("#SBATCH --time=02:00:00"));
  const std::string tasks = read_text(dir / "slurm" / "tasks-1.txt");
  CHECK(lines(tasks) == 8);
  CHECK_THAT(tasks, Catch::Contains("SCo_rp0.5_vt-11.7\n"));
  CHECK(nlohmann::json::parse(read_text(dir / "manifest.json"))["slurm_jobs"].empty());
  const std::string manifest = read_text(dir / "manifest.json");
  expect_refused(run_gcstream("suite submit " + dir.string() + " --scheduler slurm", "PATH=/nonexistent"), "sbatch not found on PATH");
  CHECK(read_text(dir / "manifest.json") == manifest);
  expect_refused(run_gcstream("suite submit " + dir.string() + " --scheduler slurm --time 1h --dry-run"), "--time '1h'");
  // A cluster's environment set-up: the lines run in the task's shell before gcstream.
  std::ofstream(dir / "env.sh") << "module load pocl\nexport OMP_NUM_THREADS=4\n";
  const auto setup = run_gcstream("suite submit " + dir.string() + " --scheduler slurm --dry-run --setup 'source /opt/venv/bin/activate'"
                                  " --setup-file " + (dir / "env.sh").string());
  REQUIRE(setup.status == 0);
  const std::string with_setup = read_text(dir / "slurm" / "array.sbatch");
  const auto at = [&](const std::string& s) { return with_setup.find(s); };
  CHECK(at("source /opt/venv/bin/activate\nmodule load pocl\nexport OMP_NUM_THREADS=4\n") != std::string::npos);
  CHECK(at("module load pocl") > at("#SBATCH --requeue"));
  CHECK(at("module load pocl") < at("gcstream="));
  CHECK(std::system(("bash -n " + (dir / "slurm" / "array.sbatch").string()).c_str()) == 0);
  const auto missing = run_gcstream("suite submit " + dir.string() + " --scheduler slurm --dry-run --setup-file /nonexistent");
  CHECK(missing.status == 2);  // a usage error
  CHECK_THAT(missing.err, Catch::Contains("--setup-file") && Catch::Contains("/nonexistent"));
  expect_refused(run_gcstream("suite status " + (dir / "runs").string()), "not a planned suite");
  fs::remove_all(dir);
}

TEST_CASE("suite submit --runs: one array task per named run, in their order, and an unknown or repeated name writes nothing") {
  const fs::path dir = fresh_dir("dry-pick");
  REQUIRE(run_gcstream("suite plan " + kSmoke + " --out " + dir.string()).status == 0);
  const std::string manifest = read_text(dir / "manifest.json");
  expect_refused(run_gcstream("suite submit " + dir.string() + " --scheduler slurm --dry-run --runs SCo_rp0.5_vt10.8,SCo_rp9_vt0"),
                 "--runs: no run SCo_rp9_vt0");
  expect_refused(run_gcstream("suite submit " + dir.string() + " --scheduler slurm --dry-run --runs SCo_rp0.5_vt10.8,SCo_rp0.5_vt10.8"),
                 "--runs names SCo_rp0.5_vt10.8 twice");
  CHECK_FALSE(fs::exists(dir / "slurm"));
  CHECK(read_text(dir / "manifest.json") == manifest);
  const auto dry = run_gcstream("suite submit " + dir.string() + " --scheduler slurm --dry-run --runs SCo_rp0.5_vt10.8,SCu_rp0.5_vt-20.5");
  REQUIRE(dry.status == 0);
  CHECK(read_text(dir / "slurm" / "tasks-1.txt") == "SCo_rp0.5_vt10.8\nSCu_rp0.5_vt-20.5\n");
  CHECK_THAT(read_text(dir / "slurm" / "array.sbatch"), Catch::Contains("#SBATCH --array=0-1\n"));
  fs::remove_all(dir);
}
