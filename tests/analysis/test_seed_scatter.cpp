// Realisations in a results table (analysis/seed_scatter.h): runs that differ only in
// Seed:value, their mean and scatter, and how a population fit takes them.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <sstream>

#include "support/temp_dir.h"
#include "analysis/population_table.h"
#include "analysis/seed_scatter.h"

using namespace gcstream::analysis;

namespace {

// n_points grid points (Cluster:v_t = 0, 1, ...) of n_seeds runs each: w = 100 + 50 v_t
// plus a between-seed scatter `scatter`, measurement errors err (not added: the scatter
// is the whole spread).
std::string seeded_table(int n_points, int n_seeds, double scatter, double err, unsigned rng_seed) {
  std::mt19937 rng(rng_seed);
  std::normal_distribution<double> noise(0.0, scatter);
  std::ostringstream csv;
  csv << "name,model,w_pc,w_pc_err,Subhalo:model,Cluster:v_t,Seed:value\n";
  for (int p = 0; p < n_points; ++p)
    for (int s = 1; s <= n_seeds; ++s)
      csv << "vt" << p << "_seed" << s << ",SCo," << 100 + 50 * p + noise(rng) << "," << err << ",SCo," << p << "," << s
          << "\n";
  return csv.str();
}

}  // namespace

TEST_CASE("seed summaries: mean, scatter between seeds, and the mean's uncertainty", "[population][seeds]") {
  const auto s = summarize_seeds({1, 2, 3}, {0.1, 0.1, 0.1});
  CHECK(s.n == 3);
  CHECK(s.mean == Approx(2));
  CHECK(s.scatter == Approx(1));
  CHECK(s.mean_err == Approx(1 / std::sqrt(3.0)));
  // Two runs that agree by chance: the measurement errors bound the mean's uncertainty.
  const auto close = summarize_seeds({10, 10.01}, {5, 5});
  CHECK(close.scatter == Approx(0.01 / std::sqrt(2.0)));
  CHECK(close.mean_err == Approx(5 / std::sqrt(2.0)));
  // No uncertainties (f_GC): the scatter alone; one run has no scatter.
  CHECK(summarize_seeds({0.9, 0.8}, {}).mean_err == Approx(std::sqrt(0.005) / std::sqrt(2.0)));
  const auto one = summarize_seeds({7}, {2});
  CHECK(std::isnan(one.scatter));
  CHECK(one.mean_err == Approx(2));
  CHECK_THROWS(summarize_seeds({}, {}));
  CHECK_THROWS(summarize_seeds({1, 2}, {1}));
}

TEST_CASE("seed points: runs of one grid point grouped, unfinished runs skipped, none without Seed:value",
          "[population][seeds]") {
  const gcstream::test::TempDir dir("seed-scatter");
  const auto t = read_csv(dir.write("points.csv",
                                      "name,model,f_gc,w_pc,w_pc_err,Cluster:v_t,Seed:value\n"
                                      "a1,SCo,0.9,100,10,4.9,1\n"
                                      "b1,SCo,0.8,200,20,2.9,1\n"
                                      "a2,SCo,0.7,140,10,4.9,2\n"
                                      "b2,SCo,0.6,,,2.9,2\n"
                                      "a3,SCo,0.8,120,10,4.9,3\n"));
  CHECK(grid_point(t, 0) == "Cluster:v_t=4.9");
  const auto w = seed_points(t, "w_pc", "w_pc_err");
  REQUIRE(w.size() == 1);  // b has one run with a stream
  CHECK(w[0].point == "Cluster:v_t=4.9");
  CHECK(w[0].runs == std::vector<std::string>{"a1", "a2", "a3"});
  CHECK(w[0].summary.mean == Approx(120));
  CHECK(w[0].summary.scatter == Approx(20));
  const auto f = seed_points(t, "f_gc", "");
  REQUIRE(f.size() == 2);
  CHECK(f[1].summary.mean == Approx(0.7));
  CHECK(pooled_seed_scatter(f) == Approx(std::sqrt((2 * 0.01 + 1 * 0.02) / 3)));
  CHECK(std::isnan(pooled_seed_scatter({})));

  const auto no_seeds = read_csv(dir.write("noseeds.csv", "name,model,w_pc,w_pc_err,Cluster:v_t\na,SCo,1,1,2\nb,SCo,2,1,2\n"));
  CHECK(seed_points(no_seeds, "w_pc", "w_pc_err").empty());
}

TEST_CASE("pooled seed scatter recovers a known realisation scatter", "[population][seeds]") {
  const gcstream::test::TempDir dir("seed-scatter");
  // 40 grid points of 3 seeds: 80 degrees of freedom, so the pooled estimate of 20 lies
  // within ~8% (1 sigma) of it; 25% is 3 sigma.
  const auto t = read_csv(dir.write("pooled.csv", seeded_table(40, 3, 20.0, 1.0, 11)));
  const auto points = seed_points(t, "w_pc", "w_pc_err");
  REQUIRE(points.size() == 40);
  CHECK(pooled_seed_scatter(points) == Approx(20.0).epsilon(0.25));
}

TEST_CASE("population groups: seeds as intrinsic scatter or merged into one stream per grid point",
          "[population][seeds]") {
  const gcstream::test::TempDir dir("seed-scatter");
  const auto t = read_csv(dir.write("groups.csv", seeded_table(4, 3, 20.0, 5.0, 3)));
  const auto intrinsic = group_measurements(t, "model", "w_pc");
  REQUIRE(intrinsic.size() == 1);
  CHECK(intrinsic[0].m.size() == 12);
  REQUIRE(intrinsic[0].seeds.size() == 4);
  const auto merged = group_measurements(t, "model", "w_pc", SeedHandling::separate);
  REQUIRE(merged[0].m.size() == 4);
  for (std::size_t p = 0; p < 4; ++p) {
    const auto& s = intrinsic[0].seeds[p].summary;
    CHECK(merged[0].m.x[p] == Approx(s.mean));
    CHECK(merged[0].m.err[p] == Approx(s.mean_err));
    CHECK(merged[0].m.x[p] == Approx(100 + 50.0 * p).margin(4 * 20 / std::sqrt(3.0)));
  }
  CHECK(merged[0].stream_names[0] == "vt0_seed1+vt0_seed2+vt0_seed3");
  // One grid point of three seeds is one stream once merged: too few for eq. 1.
  const auto one_point = read_csv(dir.write("onepoint.csv", seeded_table(1, 3, 20.0, 5.0, 5)));
  CHECK(group_measurements(one_point, "model", "w_pc").at(0).m.size() == 3);
  CHECK_THROWS_WITH(group_measurements(one_point, "model", "w_pc", SeedHandling::separate),
                    Catch::Contains("has 1 stream") && Catch::Contains("seeds merged"));
  CHECK(parse_seed_handling("separate") == SeedHandling::separate);
  CHECK_THROWS(parse_seed_handling("pooled"));
}
