// The reports that moved out of the CLI into analysis/: analyze's JSON report (also of a
// snapshot in memory), population's and classify's records, a suite's results table and
// its seed scatter. The CLI's output of each is checked end to end in tests/e2e.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/analyze_report.h"
#include "analysis/classify_report.h"
#include "analysis/population_report.h"
#include "analysis/report_json.h"
#include "analysis/results_table.h"
#include "analysis/suite_results.h"
#include "analysis/synthetic_stream.h"
#include "support/temp_dir.h"

using namespace gcstream;
using namespace gcstream::analysis;
using nlohmann::json;

TEST_CASE("analyze_report of a snapshot in memory is the report of the file that holds it", "[analysis][report]") {
  test::TempDir dir("analyze-report");
  test::ArcSpec arc;
  arc.n = 3000;
  arc.sigma_v = 1;
  const std::string file = (dir.path / "arc.hdf5").string();
  io::write_snapshot(file, test::make_arc_stream(arc));

  AnalyzeOptions o;
  o.input = file;
  o.segment_deg = {5, 10};
  std::vector<std::string> seen;
  const AnalyzeOutput from_file = analyze_report(o, [&](const std::string& f, const StreamAnalysis& a) {
    seen.push_back(f);
    CHECK(a.n_species == 3000);
  });
  CHECK(seen == std::vector<std::string>{file});
  CHECK_FALSE(from_file.is_run_dir);
  CHECK_FALSE(from_file.report.contains("time_series"));
  const json& s = from_file.report["snapshots"].at(0);
  REQUIRE(s["status"] == "ok");
  CHECK(s["statistics"].size() == 2);
  CHECK(s["w_pc"] == s["statistics"][0]["w_pc"]);
  CHECK(from_file.report["options"]["segment_deg"] == json({5.0, 10.0}));
  CHECK(from_file.report["observer"]["name"].is_string());

  const AnalyzeOutput in_memory = analyze_report(io::read_snapshot(file), file, o);
  CHECK(in_memory.report == from_file.report);
  CHECK(in_memory.points == from_file.points);

  o.input = (dir.path / "missing.hdf5").string();
  CHECK_THROWS_WITH(analyze_report(o), Catch::Contains("missing.hdf5: no such file or directory"));
  o.input = file;
  o.linalg = "gpu";
  CHECK_THROWS_WITH(analyze_report(o), Catch::Contains("--linalg must be cpu or clblast"));
}

namespace {

// Groups a, b of 4 streams and c of 2 (left out), w_pc only.
CsvTable small_table(const test::TempDir& dir) {
  std::ostringstream csv;
  csv << "name,model,w_pc,w_pc_err\n";
  const double w[] = {100, 120, 90, 110};
  for (int i = 0; i < 4; ++i) csv << "a" << i << ",a," << w[i] << ",10\n";
  for (int i = 0; i < 4; ++i) csv << "b" << i << ",b," << 3 * w[i] << ",30\n";
  csv << "c0,c,50,5\nc1,c,55,5\nc2,c,,\n";
  return read_csv(dir.write("results.csv", csv.str()));
}

}  // namespace

TEST_CASE("population_report fits every group, names the small ones, and hands each over before and after its fit",
          "[analysis][report][population]") {
  test::TempDir dir("population-report");
  const CsvTable t = small_table(dir);
  PopulationOptions o;
  o.statistics = {"w_pc"};
  o.sampler.steps = 400;
  o.sampler.max_samples = 50;
  std::vector<std::string> events;
  const PopulationReport r = population_report(t, o, [&](const PopulationEntry& e) {
    events.push_back(e.group.name + (e.record ? ((*e.record)["skipped"] == true ? ":skipped" : ":fit") : ":before"));
    CHECK(e.statistic == "w_pc");
    CHECK(e.column == "w_pc");
  });
  CHECK(events == std::vector<std::string>{"a:before", "a:fit", "b:before", "b:fit", "c:before", "c:skipped"});
  REQUIRE(r.records.size() == 3);
  REQUIRE(r.points.size() == 3);  // the left-out group's runs are drawn too
  CHECK(r.points[2]["group"] == "c");
  CHECK(r.points[2]["value"].size() < 3);
  const json& a = r.records[0];
  CHECK(a["group"] == "a");
  CHECK(a["n"] == 4);
  CHECK(a["mean_median"].get<double>() == Approx(105).margin(15));
  CHECK(a["samples"]["mean"].size() <= 50);
  CHECK(a["sampler"]["steps"] == 400);
  CHECK(a["prior"] == "flat");
  const json& c = r.records[2];
  CHECK(c["skipped"] == true);
  CHECK(c["without_value"] == json({"c2"}));
  CHECK_THAT(c["reason"].get<std::string>(), Catch::Contains("2 streams"));

  o.statistics = {"w"};
  CHECK_THROWS_WITH(population_report(t, o), Catch::Contains("unknown statistic 'w'"));
  o.statistics = {"w_pc"};
  o.segment_deg = 0;
  CHECK_THROWS_WITH(population_report(t, o), Catch::Contains("segment length must be positive"));
  CHECK(population_results_path(dir.path.string()) == (dir.path / "results.csv").string());
  test::TempDir empty("population-report-empty");
  CHECK_THROWS_WITH(population_results_path(empty.path.string()), Catch::Contains("no results.csv"));
  CHECK(population_results_path("x.csv") == "x.csv");
}

TEST_CASE("classify_report reads populations and streams and names what it refuses", "[analysis][report][classify]") {
  test::TempDir dir("classify-report");
  const json pops_doc = json::array({
      {{"group", "in_situ"}, {"statistic", "w_pc"}, {"mean_median", 45.0}, {"dispersion_median", 15.0}},
      {{"group", "SCo"}, {"statistic", "w_pc"}, {"mean_median", 260.0}, {"dispersion_median", 25.0}},
      {{"group", "tiny"}, {"statistic", "w_pc"}, {"skipped", true}},
  });
  const auto pops = populations_from_json(pops_doc, "mine");
  REQUIRE(pops.size() == 2);
  CHECK(pops[1].kind == "cored");
  CHECK_THROWS_WITH(populations_from_json(json::array({{{"group", "x"}}}), "mine"),
                    Catch::Equals("mine: record 1 lacks 'statistic'"));
  CHECK_THROWS_WITH(populations_from_json(json::object(), "mine"), Catch::Contains("mine: expected a non-empty array"));
  CHECK_THROWS_WITH(read_populations((dir.path / "none.json").string()), Catch::Contains("cannot open the populations file"));

  const auto streams = streams_from_table(read_csv(dir.write("s.csv", "name,w_pc,w_pc_err\nnear,50,5\nfar,250,20\n")));
  REQUIRE(streams.size() == 2);
  CHECK(streams[1].values.at("w_pc").err == 20);
  CHECK_THROWS_WITH(read_streams(dir.write("bad.csv", "name,w_pc,w_pc_err\nx,50,-1\n")),
                    Catch::Contains("line 2: w_pc_err must be positive"));

  const Classification cl = classify(streams[0], pops, ClassifyOptions{});
  const json r = classification_record(streams[0], pops, cl);
  CHECK(r["name"] == "near");
  CHECK(r["most_probable"] == "in_situ");
  CHECK(r["p_in_situ"].get<double>() > 0.9);
  CHECK(r["p_SCo"].is_number());
  CHECK(r["p_SCu"].is_null());  // not among the populations
  CHECK(r["values"]["w_pc"]["err"] == 5.0);
  CHECK(r["log_likelihood"].contains("SCo"));
}

TEST_CASE("results table: the contract columns, the cells of each record and the scatter between seeds",
          "[analysis][report][suite]") {
  const std::vector<double> seg{5, 10};
  const std::vector<std::string> keys{"Cluster:v_t", "Seed:value"};
  const auto columns = results_columns(seg, keys);
  REQUIRE(columns.size() == 6 + 12 + 11 + 2);
  CHECK(columns[6] == "w_pc");
  CHECK(columns[12] == "w_pc_10deg");
  CHECK(columns[13] == "w_pc_err_10deg");
  CHECK(columns.back() == "Seed:value");
  CHECK(segment_suffix(2.5) == "_2.5deg");

  json records = json::array();
  for (int s = 1; s <= 3; ++s)
    records.push_back({{"name", "run" + std::to_string(s)}, {"state", "done"}, {"status", "ok"}, {"f_gc", 0.25 * s},
                       {"n_stream", 100 * s},
                       {"parameters", {{"Cluster:v_t", "11.7"}, {"Seed:value", std::to_string(s)}}},
                       {"statistics", json::array({{{"w_pc", 100.0 + s}, {"w_pc_err", 5.0}, {"segment_deg", 5}},
                                                   {{"w_pc", 200.0 / 3}, {"w_pc_err", 2.0}, {"segment_deg", 10}}})}});
  records.push_back({{"name", "late"}, {"state", "running"}, {"reason", "not finished (running), \"soon\""},
                     {"parameters", {{"Cluster:v_t", "11.7"}, {"Seed:value", "4"}}}});
  const std::string csv = results_csv(records, seg, keys);
  std::istringstream in(csv);
  std::string header, line1, line4;
  std::getline(in, header);
  std::getline(in, line1);
  std::getline(in, line4), std::getline(in, line4), std::getline(in, line4);
  CHECK(header.rfind("name,model,r_p,v_t,f_gc,n_stream,w_pc,w_pc_err,", 0) == 0);
  CHECK(line1.rfind("run1,,,,0.25,100,101,5,,,,,66.66666667,2,", 0) == 0);
  CHECK_THAT(line4, Catch::Contains("late,") && Catch::Contains("\"not finished (running), \"\"soon\"\"\""));

  test::TempDir dir("results-table");
  const auto seeds = results_seed_scatter(read_csv(dir.write("results.csv", csv)), seg);
  REQUIRE(seeds.points.size() == 1);
  CHECK(seeds.points[0]["point"] == "Cluster:v_t=11.7");
  const json& w = seeds.points[0]["statistics"]["w_pc"];
  CHECK(w["n"] == 3);
  CHECK(w["mean"].get<double>() == Approx(102));
  CHECK(w["scatter"].get<double>() == Approx(1));
  CHECK(seeds.columns.front() == "f_gc");
  CHECK(seeds.columns.back() == "sigma_vlos_10deg");
}

TEST_CASE("collect_runs lists runs that have not finished with their reason, and the table holds them",
          "[analysis][report][suite]") {
  test::TempDir dir("collect-runs");
  const json manifest = {{"format", "gcstream suite manifest"}, {"version", 1}, {"grid_keys", {"Cluster:v_t"}},
                         {"runs", json::array({{{"name", "a"}, {"directory", "runs/a"}, {"model", "SCo"},
                                                {"parameters", {{"Cluster:v_t", "1"}}}},
                                               {{"name", "b"}, {"directory", "runs/b"}, {"parameters", {{"Cluster:v_t", "2"}}}}})}};
  std::ofstream((dir.path / "manifest.json").string()) << manifest.dump();
  std::vector<std::string> seen;
  Collection c = collect_runs(dir.path.string(), {5}, [&](const CollectedRun& r) {
    CHECK(r.outcome == CollectedRun::Outcome::unfinished);
    seen.push_back(r.record["name"]);
  });
  CHECK(seen == std::vector<std::string>{"a", "b"});
  CHECK(c.unfinished == seen);
  CHECK(c.analyzed + c.cached + c.streams == 0);
  CHECK(c.results[0]["reason"] == "not finished (pending)");
  write_results_table(c);
  write_seed_scatter(c);
  const CsvTable t = read_csv((dir.path / "results.csv").string());
  REQUIRE(t.rows.size() == 2);
  CHECK(t.rows[0][t.column("model")] == "SCo");
  CHECK(t.rows[1][t.column("Cluster:v_t")] == "2");
  CHECK(t.rows[1][t.column("state")] == "pending");
  CHECK(c.seeds.points.empty());
  CHECK_FALSE(std::filesystem::exists(dir.path / "seed_scatter.json"));
  CHECK(json::parse(std::ifstream((dir.path / "results.json").string())) == c.results);
  CHECK_THROWS_WITH(collect_runs((dir.path / "nowhere").string(), {5}), Catch::Contains("not a planned suite"));
}

TEST_CASE("number_or_nan reads a statistic a segmentation may lack", "[analysis][report]") {
  // A run whose 5-degree segments hold too few stars but whose 20-degree ones do: its
  // 5-degree statistics are null in the collected record, and collect printed that row
  // through json::value(), which threw on null.
  const nlohmann::json st = {{"w_pc", nullptr}, {"sigma_lz", 15.5}};
  CHECK(std::isnan(gcstream::analysis::number_or_nan(st, "w_pc")));
  CHECK(std::isnan(gcstream::analysis::number_or_nan(st, "sigma_vlos")));
  CHECK(gcstream::analysis::number_or_nan(st, "sigma_lz") == 15.5);
}
