// Realisations through a suite: Seed:value as a grid dimension, and suite collect's mean
// and scatter between the seeds of a grid point (DIR/seed_scatter.json).
#include <catch2/catch.hpp>

#include <cmath>
#include <algorithm>
#include <vector>

#include "e2e/suite_support.h"

namespace {

// The smoke suite's SCo set-up, one grid point, three seeds, 1.5 Gyr.
const char* kSeedSuite = R"(Suite:
  name: seeds-smoke
  seed: 7
Base:
  HostGalaxy:
    model: DB98
  Subhalo:
    model: SCo
    particle_mass: 1e6
    softening: 0.05
  Cluster:
    W0: 2.5
    tidal_radius: 0.2
    mass: 5e4
    particle_mass: 25
    softening: 0.002
  Orbit:
    radius: 60
    eccentricity: 0.5
  Integration:
    t_end: 1.5
    dt_max: 1
    fixed_step: true
  Gravity:
    solver: direct
  Output:
    snapshot_interval: 0.5
    diagnostics_interval: 10
Grid:
  Cluster:r_p: [0.5]
  Cluster:v_t: [11.7]
  Seed:value: [1, 2, 3]
)";

}  // namespace

TEST_CASE("suite collect gives the mean and the scatter between the seeds of a grid point") {
  const fs::path root = fresh_dir("seeds");
  fs::create_directories(root);
  const fs::path suite_file = root / "seeds.yaml", dir = root / "suite";
  std::ofstream(suite_file) << kSeedSuite;
  REQUIRE(run_gcstream("suite plan " + suite_file.string() + " --out " + dir.string()).status == 0);
  const auto run = run_gcstream("suite run " + dir.string() + " --jobs 2");
  INFO(run.out << run.err);
  REQUIRE(run.status == 0);
  const auto collect = run_gcstream("suite collect " + dir.string() + " --json -");
  INFO(collect.err);
  REQUIRE(collect.status == 0);
  CHECK_THAT(collect.err, Catch::Contains("between seeds"));  // the table, beside the JSON on stdout
  const auto points = nlohmann::json::parse(read_text(dir / "seed_scatter.json"));
  REQUIRE(points.size() == 1);
  CHECK(points[0]["point"] == "Cluster:r_p=0.5, Cluster:v_t=11.7");

  for (const auto& [name, r] : by_name(status_json(dir))) CHECK(r["state"] == "done");

  // w's mean, sample standard deviation and the mean's uncertainty, from the runs' own
  // records (this coarse GC dissolves: f_GC is 0 in every realisation, its scatter 0).
  const auto runs = nlohmann::json::parse(collect.out);
  REQUIRE(runs.size() == 3);
  std::vector<double> w, err;
  for (const auto& r : runs) {
    REQUIRE(r["statistics"][0]["w_pc"].is_number());
    w.push_back(r["statistics"][0]["w_pc"].get<double>());
    err.push_back(r["statistics"][0]["w_pc_err"].get<double>());
  }
  const double mean = (w[0] + w[1] + w[2]) / 3;
  double ss = 0, e2 = 0;
  for (std::size_t i = 0; i < 3; ++i) ss += (w[i] - mean) * (w[i] - mean), e2 += err[i] * err[i];
  const double scatter = std::sqrt(ss / 2);
  const auto& st = points[0]["statistics"];
  CHECK(st["f_gc"]["n"] == 3);
  CHECK(st["w_pc"]["n"] == 3);
  CHECK(st["w_pc"]["runs"].size() == 3);
  CHECK(st["w_pc"]["mean"].get<double>() == Approx(mean));
  CHECK(st["w_pc"]["scatter"].get<double>() == Approx(scatter));
  CHECK(st["w_pc"]["mean_err"].get<double>() == Approx(std::max(scatter, std::sqrt(e2 / 3)) / std::sqrt(3.0)));
  CHECK(scatter > 0);  // the seeds give different realisations
  std::printf("seeds suite: w %.1f +- %.1f pc, scatter between seeds %.1f pc\n", mean,
              st["w_pc"]["mean_err"].get<double>(), scatter);

  // population: each seed a stream by default; merged, one grid point is one stream.
  const auto intrinsic = run_gcstream("population " + dir.string() + " --statistics w_pc --steps 400 --json -");
  CHECK(intrinsic.status == 0);
  const auto fit = nlohmann::json::parse(intrinsic.out);
  CHECK(fit[0]["n"] == 3);
  CHECK(fit[0]["seed_points"].size() == 1);
  CHECK(fit[0]["seed_scatter"].get<double>() == Approx(scatter));
  const auto merged = run_gcstream("population " + dir.string() + " --statistics w_pc --seed-scatter separate");
  CHECK(merged.status == 1);
  CHECK_THAT(merged.err, Catch::Contains("has 1 stream") && Catch::Contains("seeds merged"));
  CHECK(lines(merged.err) == 1);

  // compare: the other seeds against the first, in units of the seeds' own scatter.
  const std::string first = runs[0]["name"];
  const auto compare = run_gcstream("suite compare " + dir.string() + " --reference " + first + " --scatter " +
                                    dir.string() + " --json -");
  INFO(compare.err);
  REQUIRE(compare.status == 0);
  const auto table = nlohmann::json::parse(compare.out);
  REQUIRE(table["runs"].size() == 2);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& r = table["runs"][k];
    CHECK(r["run"] == runs[k + 1]["name"]);
    bool saw_w = false, saw_history = false;
    for (const auto& q : r["quantities"]) {
      saw_history = saw_history || q["quantity"] == "r_com_kpc";
      if (q["quantity"] != "w_pc") continue;
      saw_w = true;
      CHECK(q["difference"].get<double>() == Approx(w[k + 1] - w[0]));
      CHECK(q["seed_scatter"].get<double>() == Approx(scatter));
      CHECK(q["within"].get<bool>() == (std::abs(w[k + 1] - w[0]) <= scatter));
    }
    CHECK(saw_w);
    CHECK(r["rms_scaled_difference"].is_number());
    CHECK(saw_history);  // r_com from each run's diagnostics.csv
  }
  CHECK_THAT(compare.err, Catch::Contains("differences within the seed scatter"));
  // Bad input: one line each, naming the problem.
  const auto no_run = run_gcstream("suite compare " + dir.string() + " --reference no_such_run");
  CHECK(no_run.status != 0);
  CHECK_THAT(no_run.err, Catch::Contains("no_such_run"));
  CHECK(lines(no_run.err) == 1);
  const auto no_scatter = run_gcstream("suite compare " + dir.string() + " --reference " + first + " --scatter " +
                                       (root / "missing").string());
  CHECK(no_scatter.status != 0);
  CHECK_THAT(no_scatter.err, Catch::Contains("seed_scatter") || Catch::Contains("missing"));
  CHECK(lines(no_scatter.err) == 1);
  fs::remove_all(root);
}
