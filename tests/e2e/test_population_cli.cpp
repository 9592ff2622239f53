// gcstream population and gcstream classify as users call them, on a seeded synthetic
// results table with the column contract of `suite collect`.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "e2e/gcstream_process.h"

namespace fs = std::filesystem;

namespace {

struct Truth {
  const char* model;
  double w, w_sd, lz, lz_sd, v, v_sd;
};
// The paper's in-situ, SCo and SCu populations (docs/physics.md#reference-results).
const Truth kTruth[] = {{"in_situ", 45, 15, 9, 1, 0.7, 0.2}, {"SCo", 260, 25, 35, 3, 2.0, 0.3}, {"SCu", 745, 30, 110, 5, 5.5, 0.5}};

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("gcstream-population-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A results table: `per_model` runs of each model, 10% measurement errors, 5- and 10-degree columns.
void write_results(const fs::path& csv, int per_model, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::ofstream out(csv);
  out << "name,model,seed,w_pc,w_pc_err,sigma_lz,sigma_lz_err,sigma_vlos,sigma_vlos_err,"
         "w_pc_10deg,w_pc_10deg_err,sigma_lz_10deg,sigma_lz_10deg_err,sigma_vlos_10deg,sigma_vlos_10deg_err\n";
  for (const auto& t : kTruth)
    for (int i = 0; i < per_model; ++i) {
      out << t.model << "_" << i << "," << t.model << "," << i;
      for (double scale : {1.0, 1.4})
        for (auto [m, s] : {std::pair{t.w, t.w_sd}, std::pair{t.lz, t.lz_sd}, std::pair{t.v, t.v_sd}}) {
          const double err = 0.1 * m;
          out << "," << scale * (m + s * normal(rng) + err * normal(rng)) << "," << scale * err;
        }
      out << "\n";
    }
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("population fits every group and statistic of a results table and draws the comparison figure",
          "[e2e][population]") {
  const fs::path dir = scratch("suite");
  write_results(dir / "results.csv", 10, 3);
  const fs::path fig = dir / "figures";
  const auto r = gcstream("population " + dir.string() + " --json - --plot " + fig.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto doc = nlohmann::json::parse(r.out);
  REQUIRE(doc.size() == 9);  // 3 models x 3 statistics
  for (const auto& rec : doc) {
    for (const char* key : {"group", "statistic", "n", "mean_median", "mean_p16", "mean_p84", "dispersion_median",
                            "dispersion_p16", "dispersion_p84", "sampler", "grid", "samples"})
      CHECK(rec.contains(key));
    CHECK(rec["n"] == 10);
    CHECK(rec["mean_p16"] <= rec["mean_median"]);
    CHECK(rec["mean_median"] <= rec["mean_p84"]);
    CHECK(rec["sampler"]["acceptance"].get<double>() > 0.2);
    CHECK(rec["sampler"]["long_enough"] == true);  // the default 3000 steps are > 50 tau
    // Each model's mean within 4 posterior widths of the truth it was drawn from.
    for (const auto& t : kTruth)
      if (rec["group"] == t.model) {
        const double truth = rec["statistic"] == "w_pc" ? t.w : rec["statistic"] == "sigma_lz" ? t.lz : t.v;
        const double width = rec["mean_p84"].get<double>() - rec["mean_p16"].get<double>();
        CHECK(std::abs(rec["mean_median"].get<double>() - truth) < 4 * width);
      }
  }
  CHECK(fs::file_size(fig / "population_comparison.png") > 10000);
  // The table goes to stderr when the JSON takes stdout.
  CHECK(r.err.find("SCu") != std::string::npos);

  // The same table by file, 10-degree columns, grouped by another column.
  const auto ten = gcstream("population " + (dir / "results.csv").string() + " --segment-deg 10 --statistics w_pc --steps 600 --json -");
  INFO(ten.err);
  REQUIRE(ten.status == 0);
  const auto tdoc = nlohmann::json::parse(ten.out);
  REQUIRE(tdoc.size() == 3);
  CHECK(tdoc[0]["column"] == "w_pc_10deg");
  CHECK(ten.err.find("fewer than 50 autocorrelation times") != std::string::npos);  // 450 steps after burn-in
  fs::remove_all(dir.parent_path());
}

TEST_CASE("classify uses the paper's populations by default and a population JSON when given", "[e2e][population]") {
  const auto r = gcstream("classify --w 255+-25 --sigma-lz 34+-4 --sigma-vlos 2.1+-0.3 --name cored-like --json -");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto doc = nlohmann::json::parse(r.out);
  REQUIRE(doc.size() == 1);
  const auto& rec = doc[0];
  CHECK(rec["name"] == "cored-like");
  double sum = 0;
  for (const char* key : {"p_in_situ", "p_SCu", "p_SCo", "p_LCu", "p_LCo"}) sum += rec[key].get<double>();
  CHECK(sum == Approx(1.0));
  CHECK(rec["p_cored"].get<double>() == Approx(rec["p_SCo"].get<double>() + rec["p_LCo"].get<double>()));
  CHECK(rec["p_cored"].get<double>() > 0.95);
  CHECK(rec["log_likelihood"].size() == 5);
  CHECK(rec["far_from_all"] == false);

  // A stream far from every population is flagged in the table and the JSON.
  const auto far = gcstream("classify --w 5000+-100 --sigma-vlos 30+-2 --json -");
  REQUIRE(far.status == 0);
  CHECK(nlohmann::json::parse(far.out)[0]["far_from_all"] == true);
  CHECK(far.err.find("far from every population") != std::string::npos);

  // A user's fitted populations (with posterior samples) replace the paper's.
  const fs::path dir = scratch("user");
  write_results(dir / "results.csv", 8, 5);
  const fs::path pops = dir / "populations.json";
  REQUIRE(gcstream("population " + (dir / "results.csv").string() + " --steps 800 --samples 300 --json " + pops.string()).status == 0);
  const auto u = gcstream("classify --w 700+-70 --sigma-vlos 5+-0.5 --populations " + pops.string() + " --json -");
  INFO(u.err);
  REQUIRE(u.status == 0);
  const auto udoc = nlohmann::json::parse(u.out)[0];
  CHECK(udoc["p_cuspy"].get<double>() > 0.95);
  CHECK(udoc["p_LCu"].is_null());  // not among the user's populations
  CHECK(udoc["log_likelihood"].size() == 3);
  fs::remove_all(dir.parent_path());
}

TEST_CASE("classify prints a table for a CSV of Milky Way streams", "[e2e][population]") {
  const std::string mw = std::string(GCSTREAM_SOURCE_DIR) + "/analysis/data/milky_way_streams.csv";
  const auto r = gcstream("classify --streams " + mw + " --json -");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto doc = nlohmann::json::parse(r.out);
  REQUIRE(doc.size() == 7);
  for (const auto& rec : doc)
    if (rec["name"] == "Pal5" || rec["name"] == "Gaia-1") CHECK(rec["most_probable"] == "in_situ");
  CHECK(r.err.find("Jhelum") != std::string::npos);
}

TEST_CASE("population and classify refuse bad input with one line and a non-zero exit", "[e2e][population]") {
  const fs::path dir = scratch("bad");
  const fs::path good = dir / "good.csv";
  write_results(good, 4, 1);
  const std::string text = read(good);
  // A copy of the table with one header cell renamed, or one cell of row SCo_1 replaced.
  auto variant = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string t = text;
    const auto at = t.find(from);
    REQUIRE(at != std::string::npos);
    t.replace(at, from.size(), to);
    std::ofstream(dir / name) << t;
    return (dir / name).string();
  };
  auto edit_cell = [&](const std::string& name, std::size_t column, const std::string& value) {
    std::stringstream in(text);
    std::string out;
    for (std::string l; std::getline(in, l);) {
      if (l.rfind("SCo_1,", 0) == 0) {
        std::size_t b = 0;
        for (std::size_t k = 0; k < column; ++k) b = l.find(',', b) + 1;
        l.replace(b, l.find(',', b) - b, value);
      }
      out += l + "\n";
    }
    std::ofstream(dir / name) << out;
    return (dir / name).string();
  };
  struct Case {
    std::string args, message;
  };
  // Only two rows of every model: no group has the 3 streams eq. 1 needs.
  {
    std::stringstream in(text);
    std::string two;
    for (std::string l; std::getline(in, l);)
      if (l.find("_2,") == std::string::npos && l.find("_3,") == std::string::npos) two += l + "\n";
    std::ofstream(dir / "two.csv") << two;
  }
  const std::vector<Case> cases = {
      {"population " + variant("nostat.csv", "sigma_vlos,sigma_vlos_err", "sv,sv_err"), "no column 'sigma_vlos'"},
      {"population " + good.string() + " --group-by subhalo", "no group column 'subhalo'"},
      {"population " + good.string() + " --segment-deg 20", "no column 'w_pc_20deg'"},
      {"population " + (dir / "two.csv").string(), "no group to fit: group 'in_situ' has 2 streams"},
      {"population " + edit_cell("zero.csv", 4, "0"), "uncertainties must be positive"},
      {"population " + edit_cell("neg.csv", 6, "-3"), "uncertainties must be positive"},
      {"population " + edit_cell("nan.csv", 7, "nan"), "is not a finite number"},
      {"population " + (dir / "missing.csv").string(), "cannot open"},
      {"population " + dir.string(), "no results.csv"},
      {"classify --w abc", "expected VALUE or VALUE+-ERROR"},
      {"classify --w 100+-0", "uncertainty must be positive"},
      {"classify --w 100+--5", "uncertainty must be positive"},
      {"classify", "give either"},
      {"classify --w 100+-10 --populations " + good.string(), "not JSON"},
      {"classify --w 100+-10 --prior cored=-1", "weight must be a number >= 0"},
      {"classify --w 100+-10 --prior warm=1", "expected in-situ=P"},
  };
  for (const auto& c : cases) {
    const auto r = gcstream(c.args);
    INFO(c.args << "\n" << r.err);
    CHECK(r.status != 0);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find(c.message) != std::string::npos);
  }
  fs::remove_all(dir.parent_path());
}

TEST_CASE("population fits the groups of 3 or more streams and names those it leaves out", "[e2e][population]") {
  // A suite half finished: SCo has its streams, SCu only two and a run without one yet.
  const fs::path dir = scratch("half");
  const fs::path csv = dir / "results.csv";
  std::ofstream(csv) << "name,model,w_pc,w_pc_err\n"
                        "SCo_0,SCo,250,25\nSCo_1,SCo,270,27\nSCo_2,SCo,262,26\nSCo_3,SCo,240,24\n"
                        "SCu_0,SCu,740,74\nSCu_1,SCu,760,76\nSCu_2,SCu,,\n";
  const fs::path fig = dir / "figures";
  const auto r = gcstream("population " + csv.string() + " --statistics w_pc --json - --plot " + fig.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto doc = nlohmann::json::parse(r.out);
  REQUIRE(doc.size() == 2);
  // The figure draws the runs of the group it leaves out too (unfitted).
  const auto plot = nlohmann::json::parse(read(fig / "population_plot.json"));
  std::vector<std::string> drawn;
  for (const auto& p : plot["points"])
    if (p["group"] == "SCu") drawn = p["name"].get<std::vector<std::string>>();
  CHECK(drawn == std::vector<std::string>{"SCu_0", "SCu_1"});
  CHECK(fs::file_size(fig / "population_comparison.png") > 10000);
  CHECK(doc[0]["group"] == "SCo");
  CHECK(doc[0]["skipped"] == false);
  CHECK(doc[0]["n"] == 4);
  CHECK(doc[0]["dispersion_median"].get<double>() > 0);
  CHECK(doc[1]["group"] == "SCu");
  CHECK(doc[1]["skipped"] == true);
  CHECK(doc[1]["n"] == 2);
  CHECK(doc[1]["reason"] == "2 streams with w_pc; eq. 1 needs at least 3");
  CHECK(doc[1]["without_value"] == nlohmann::json::array({"SCu_2"}));
  CHECK_FALSE(doc[1].contains("mean_median"));
  // The table names it, and classify reads the JSON past it.
  const auto line = r.err.find("left out: 2 streams with w_pc; eq. 1 needs at least 3");
  REQUIRE(line != std::string::npos);
  CHECK(r.err.substr(r.err.rfind('\n', line) + 1, 4) == "SCu ");
  const fs::path pops = dir / "populations.json";
  std::ofstream(pops) << r.out;
  const auto c = gcstream("classify --w 255+-25 --populations " + pops.string() + " --json -");
  INFO(c.err);
  REQUIRE(c.status == 0);
  CHECK(nlohmann::json::parse(c.out)[0]["most_probable"] == "SCo");
  fs::remove_all(dir.parent_path());
}

TEST_CASE("identical values give the grid's sigma_x, and classify refuses a population of zero variance",
          "[e2e][population]") {
  const fs::path dir = scratch("identical");
  const fs::path csv = dir / "results.csv";
  std::ofstream(csv) << "name,model,w_pc,w_pc_err\na,flat,100,10\nb,flat,100,10\nc,flat,100,10\n";
  const auto r = gcstream("population " + csv.string() + " --statistics w_pc --steps 40000 --json -");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto rec = nlohmann::json::parse(r.out)[0];
  const auto& grid = rec["grid"];
  const double n_eff = rec["sampler"]["effective_samples"].get<double>();
  std::printf("identical values through gcstream population: sigma_x %.3g [%.3g, %.3g], grid %.3g [%.3g, %.3g]; "
              "acceptance %.2f, n_eff %.0f\n",
              rec["dispersion_median"].get<double>(), rec["dispersion_p16"].get<double>(), rec["dispersion_p84"].get<double>(),
              grid["dispersion_median"].get<double>(), grid["dispersion_p16"].get<double>(), grid["dispersion_p84"].get<double>(),
              rec["sampler"]["acceptance"].get<double>(), n_eff);
  CHECK(rec["sampler"]["acceptance"].get<double>() > 0.2);
  // Within 4 Monte Carlo errors of the median, the Gaussian approximation of the quantile's
  // error (sqrt(q(1-q)/n_eff) / density) with the grid's 16-84 half-width as the scale.
  const double half = 0.5 * (grid["dispersion_p84"].get<double>() - grid["dispersion_p16"].get<double>());
  const double mc = std::sqrt(0.25 / n_eff) * std::sqrt(2 * M_PI) * half;
  CHECK(std::abs(rec["dispersion_median"].get<double>() - grid["dispersion_median"].get<double>()) < 4 * mc);
  CHECK(rec["dispersion_p16"].get<double>() > 0);
  const fs::path pops = dir / "populations.json";
  std::ofstream(pops) << r.out;
  CHECK(gcstream("classify --w 100 --populations " + pops.string()).status == 0);

  // A population JSON from a sampler stuck at sigma_x = 0, as it once wrote for this table.
  auto stuck = nlohmann::json::parse(r.out);
  stuck[0]["dispersion_median"] = 0;
  stuck[0]["samples"]["dispersion"] = std::vector<double>(stuck[0]["samples"]["dispersion"].size(), 0.0);
  std::ofstream(dir / "stuck.json") << stuck.dump();
  const auto c = gcstream("classify --w 100 --populations " + (dir / "stuck.json").string());
  CHECK(c.status != 0);
  CHECK(lines(c.err) == 1);
  CHECK_THAT(c.err, Catch::Contains("population 'flat'") && Catch::Contains("sigma_x of w_pc is 0") &&
                        !Catch::Contains("zero weight"));
  fs::remove_all(dir.parent_path());
}
