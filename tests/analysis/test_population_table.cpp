// The results-table contract read by gcstream population and classify.
#include <catch2/catch.hpp>

#include <filesystem>

#include "support/temp_dir.h"
#include "analysis/population_table.h"

using namespace gcstream::analysis;

TEST_CASE("results tables: columns per segment length, quoted cells, groups in order", "[population]") {
  const gcstream::test::TempDir dir("population-table");
  const auto path = dir.write("ok.csv",
                                "# a comment\n"
                                "name,model,w_pc,w_pc_err,w_pc_10deg,w_pc_err_10deg\n"
                                "\"run, 1\",SCo,100,10,150,15\n"
                                "r2,SCo,110,10,160,16\n"
                                "r3,SCu,700,70,900,90\r\n"
                                "r4,SCo,120,12,170,17\n"
                                "r5,SCu,720,72,950,95\n"
                                "r6,SCu,750,75,990,99\n");
  const auto t = read_csv(path);
  CHECK(t.rows.size() == 6);
  CHECK(statistic_column(t, "w_pc", 5) == "w_pc");
  CHECK(statistic_column(t, "w_pc", 10) == "w_pc_10deg");
  CHECK_THROWS_WITH(statistic_column(t, "w_pc", 20), Catch::Contains("no column 'w_pc_20deg'"));
  CHECK_THROWS_WITH(statistic_column(t, "sigma_lz", 5), Catch::Contains("no column 'sigma_lz'"));
  const auto groups = group_measurements(t, "model", "w_pc_10deg");  // errors from w_pc_err_10deg
  REQUIRE(groups.size() == 2);
  CHECK(groups[0].name == "SCo");
  CHECK(groups[0].stream_names[0] == "run, 1");
  CHECK(groups[0].m.x == std::vector<double>{150, 160, 170});
  CHECK(groups[1].m.err == std::vector<double>{90, 95, 99});
  std::filesystem::remove(path);
}

TEST_CASE("results tables: a row with the wrong number of cells names its line", "[population]") {
  const gcstream::test::TempDir dir("population-table");
  const auto path = dir.write("bad.csv", "name,model,w_pc,w_pc_err\nr1,SCo,100\n");
  CHECK_THROWS_WITH(read_csv(path), Catch::Contains("line 2: 3 cells where the header has 4"));
  std::filesystem::remove(path);
}

TEST_CASE("results tables: a run without a stream (empty cells, as suite collect lists it) is left out and named", "[population]") {
  const gcstream::test::TempDir dir("population-table");
  const auto path = dir.write("nostream.csv",
                                "name,model,w_pc,w_pc_err\n"
                                "a,SCo,100,10\n"
                                "b,SCo,,\n"
                                "c,SCo,110,11\n"
                                "d,SCo,120,12\n"
                                "e,SCo,NaN,12\n");
  const auto t = read_csv(path);
  // NaN is still an error; an empty pair is not.
  CHECK_THROWS_WITH(group_measurements(t, "model", "w_pc"), Catch::Contains("not a finite number"));
  const auto ok = dir.write("nostream-ok.csv", "name,model,w_pc,w_pc_err\na,SCo,100,10\nb,SCo,,\nc,SCo,110,11\nd,SCo,120,12\n");
  const auto groups = group_measurements(read_csv(ok), "model", "w_pc");
  REQUIRE(groups.size() == 1);
  CHECK(groups[0].m.size() == 3);
  CHECK(groups[0].without_value == std::vector<std::string>{"b"});
  // Left out, a group may fall below 3 streams: still refused.
  const auto few = dir.write("nostream-few.csv", "name,model,w_pc,w_pc_err\na,SCo,100,10\nb,SCo,,\nc,SCo,110,11\n");
  CHECK_THROWS_WITH(group_measurements(read_csv(few), "model", "w_pc"), Catch::Contains("has 2 streams"));
  std::filesystem::remove(path), std::filesystem::remove(ok), std::filesystem::remove(few);
}

TEST_CASE("results tables: groups of fewer than 3 streams are left out and named, unless no group has 3", "[population]") {
  const gcstream::test::TempDir dir("population-table");
  // A suite half finished: SCo has its three streams, SCu two and a run without one.
  const auto half = dir.write("half.csv",
                              "name,model,w_pc,w_pc_err\n"
                              "a,SCo,100,10\nb,SCu,700,70\nc,SCo,110,11\nd,SCu,720,72\ne,SCu,,\nf,SCo,120,12\n");
  const auto t = read_csv(half);
  const auto grouping = group_streams(t, "model", "w_pc");
  REQUIRE(grouping.groups.size() == 1);
  CHECK(grouping.groups[0].name == "SCo");
  CHECK(grouping.groups[0].m.size() == 3);
  REQUIRE(grouping.skipped.size() == 1);
  CHECK(grouping.skipped[0].group.name == "SCu");
  CHECK(grouping.skipped[0].group.m.size() == 2);
  CHECK(grouping.skipped[0].group.without_value == std::vector<std::string>{"e"});
  CHECK(grouping.skipped[0].reason == "2 streams with w_pc; eq. 1 needs at least 3");
  // The strict form still refuses the table.
  CHECK_THROWS_WITH(group_measurements(t, "model", "w_pc"), Catch::Contains("group 'SCu' has 2 streams"));
  // No group to fit: an error naming every group's count.
  const auto none = dir.write("none.csv", "name,model,w_pc,w_pc_err\na,SCo,100,10\nb,SCu,700,70\nc,SCo,110,11\n");
  CHECK_THROWS_WITH(group_streams(read_csv(none), "model", "w_pc"),
                    Catch::Contains("no group to fit") && Catch::Contains("group 'SCo' has 2 streams") &&
                        Catch::Contains("group 'SCu' has 1 stream with w_pc"));
  std::filesystem::remove(half), std::filesystem::remove(none);
}
