// A run's history from its diagnostics.csv, and the convergence table: runs against a
// reference run, differences read against the scatter between seeds.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "support/temp_dir.h"
#include "analysis/population_table.h"
#include "analysis/run_comparison.h"
#include "analysis/run_history.h"

using namespace gcstream::analysis;

namespace {

const char* kDiagnosticsHeader =
    "time_gyr,energy,energy_drift,gc_x,gc_y,gc_z,gc_bound_fraction,subhalo_x,subhalo_y,subhalo_z,"
    "subhalo_mass_3kpc,subhalo_bound_mass,subhalo_bound_mass_tree,r_com_kpc,wall_seconds\n";

}  // namespace

TEST_CASE("a run's history: r_com and the mass within 3 kpc at the end, the subhalo's disruption time",
          "[analysis][comparison]") {
  const gcstream::test::TempDir dir("run-comparison");
  // Bound mass measured every other row (nan between), falling below 1% of 4e7 at 3 Gyr.
  const std::string path = dir.write("diagnostics.csv", std::string(kDiagnosticsHeader) +
      "0,-1,0,0,0,0,1,0,0,0,5e7,4e7,nan,0.5,0\n"
      "1,-1,0,0,0,0,1,0,0,0,3e7,nan,nan,0.6,10\n"
      "2,-1,0,0,0,0,1,0,0,0,2e7,1e6,nan,0.7,20\n"
      "3,-1,0,0,0,0,1,0,0,0,1e7,3.9e5,nan,2.5,30\n"
      "4,-1,0,0,0,0,1,0,0,0,9e5,0,0,12.25,40\n");
  const RunHistory h = read_run_history(path);
  CHECK(h.time_gyr == 4);
  CHECK(h.r_com_kpc == 12.25);
  CHECK(h.subhalo_mass_3kpc_msun == 9e5);
  CHECK(h.subhalo_disruption_gyr == 3);

  // A surviving subhalo has no disruption time.
  const std::string alive = dir.write("alive.csv", std::string(kDiagnosticsHeader) +
      "0,-1,0,0,0,0,1,0,0,0,5e7,4e7,nan,0.5,0\n"
      "1,-1,0,0,0,0,1,0,0,0,4e7,3e7,nan,0.6,10\n");
  CHECK(std::isnan(read_run_history(alive).subhalo_disruption_gyr));

  // Not a diagnostics file, a bad cell, no rows: one line naming the file.
  const std::string other = dir.write("other.csv", "time_gyr,x\n0,1\n");
  CHECK_THROWS_WITH(read_run_history(other), Catch::Contains("r_com_kpc") && Catch::Contains(other));
  const std::string bad = dir.write("bad.csv", std::string(kDiagnosticsHeader) + "0,-1,0,0,0,0,1,0,0,0,5e7,oops,nan,0.5,0\n");
  CHECK_THROWS_WITH(read_run_history(bad), Catch::Contains("oops"));
  const std::string empty = dir.write("empty.csv", kDiagnosticsHeader);
  CHECK_THROWS_WITH(read_run_history(empty), Catch::Contains("no diagnostics rows"));
}

TEST_CASE("runs against a reference: differences, and within or outside the seed scatter", "[analysis][comparison]") {
  const gcstream::test::TempDir dir("run-comparison");
  const std::string path = dir.write("results.csv",
      "name,f_gc,w_pc,w_pc_err,sigma_lz,sigma_lz_err,w_pc_10deg,w_pc_err_10deg,state,r_com_kpc,Gravity:theta\n"
      "theta0.5,0.95,120,10,25,5,130,12,done,20,0.5\n"
      "theta0.7,0.94,126,10,25.5,5,129,12,done,22,0.7\n"
      "theta1.0,0.90,150,10,,,160,12,done,21,1.0\n"
      "theta1.2,,,,,,,,running,,1.2\n");
  const CsvTable t = read_csv(path);
  const auto columns = compared_columns(t);
  CHECK(columns == std::vector<std::string>{"f_gc", "r_com_kpc", "w_pc", "sigma_lz", "w_pc_10deg"});

  const std::map<std::string, double> scatter{{"f_gc", 0.02}, {"w_pc", 10}, {"sigma_lz", 1.2}, {"w_pc_10deg", 13}};
  const auto runs = compare_with_reference(t, "theta0.5", scatter);
  REQUIRE(runs.size() == 2);  // the unfinished run is left out
  CHECK(runs[0].run == "theta0.7");
  CHECK(runs[1].run == "theta1.0");
  // theta0.7: every difference within its scatter; r_com has none to compare with.
  CHECK(runs[0].quantities.size() == 5);
  CHECK(runs[0].with_scatter() == 4);
  CHECK(runs[0].outside() == 0);
  CHECK(runs[0].quantities[2].difference == Approx(6));
  CHECK(runs[0].quantities[2].within());
  CHECK_FALSE(runs[0].quantities[1].has_scatter());
  // theta1.0: f_gc (0.05 > 0.02), w (30 > 10) and w_10deg (30 > 13) outside; no sigma_lz.
  CHECK(runs[1].quantities.size() == 4);
  CHECK(runs[1].outside() == 3);
  CHECK(runs[1].quantities[0].difference == Approx(-0.05));
  // rms of (-0.05/0.02, 30/10, 30/13) = (2.5, 3, 2.31).
  CHECK(runs[1].rms_scaled_difference() == Approx(std::sqrt((6.25 + 9 + 30.0 * 30 / 169) / 3)));
  CHECK(std::isnan(RunDifferences{}.rms_scaled_difference()));

  CHECK_THROWS_WITH(compare_with_reference(t, "theta0.3", scatter), Catch::Contains("theta0.3"));
  CHECK_THROWS_WITH(compare_with_reference(t, "theta1.2", scatter), Catch::Contains("not finished"));
}

TEST_CASE("runs of one suite against the reference run of another", "[analysis][comparison]") {
  const gcstream::test::TempDir dir("run-comparison");
  const CsvTable reference = read_csv(dir.write("reference.csv",
      "name,f_gc,w_pc,w_pc_err,state\n"
      "theta0.5,0.95,120,10,done\n"
      "theta0.9,0.93,118,10,done\n"));
  // Candidate settings in a suite of their own, one of them named like the reference.
  const CsvTable candidates = read_csv(dir.write("candidates.csv",
      "name,f_gc,w_pc,w_pc_err,sigma_lz,state\n"
      "relative,0.96,125,10,20,done\n"
      "theta0.5,0.95,121,10,20,done\n"));
  const auto runs = compare_with_reference(candidates, reference, "theta0.5", {{"w_pc", 10}});
  REQUIRE(runs.size() == 2);  // the candidates' own theta0.5 is a run like the others
  CHECK(runs[0].run == "relative");
  CHECK(runs[0].quantities.size() == 2);  // sigma_lz: the reference has none
  CHECK(runs[0].quantities[1].difference == Approx(5));
  CHECK(runs[1].quantities[1].difference == Approx(1));
  CHECK_THROWS_WITH(compare_with_reference(candidates, reference, "relative", {}), Catch::Contains("reference.csv"));
}
