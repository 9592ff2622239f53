// A GalPot-file run is analysed in its own galaxy: the Sun of the default observer moves
// on that galaxy's v_c(8 kpc), not on the built-in DB98's.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "e2e/gcstream_process.h"

namespace fs = std::filesystem;

namespace {
// v_c(8 kpc) as `gcstream potential` reports it for `model_option` ("" or "--model FILE").
double circular_speed_at_8kpc(const std::string& model_option) {
  const auto r = gcstream("potential " + model_option + " --rotation-curve 8 --json -");
  REQUIRE(r.status == 0);
  return nlohmann::json::parse(r.out)["rotation_curve"][0]["v_c"].get<double>();
}
}  // namespace

TEST_CASE("a GalPot-file run's analysis places the Sun on that galaxy's circular speed", "[e2e][analyze]") {
  const fs::path base = fs::temp_directory_path() / ("gcstream-galpot-run-" + std::to_string(::getpid()));
  fs::remove_all(base);
  fs::create_directories(base);
  const fs::path model = base / "heavy.Tpot";
  {
    // DB98 model 1 with a twice denser halo and a 1.5 times heavier thin disc.
    std::ofstream out(model);
    out << "3\n2.4824512e+09 2 0.18 0 0\n1.3188356e+08 4 0.04 4 0\n1.1828611e+08 2 1 0 0\n"
        << "2\n1.4219101e+09 0.8 -2 2.9591549 3.830477 1000\n4.271185e+08 0.6 1.8 1.8 1 1.9\n";
  }
  const double vc_file = circular_speed_at_8kpc("--model " + model.string());
  const double vc_db98 = circular_speed_at_8kpc("");
  std::printf("v_c(8 kpc): GalPot file %.2f km/s, DB98 %.2f km/s\n", vc_file, vc_db98);
  REQUIRE(vc_file - vc_db98 > 30);  // the two galaxies really differ at the Sun

  const fs::path run = base / "run";
  const auto r = gcstream("run -P HostGalaxy:model=galpot -P HostGalaxy:galpot_file=" + model.string() +
                          " -P Cluster:particle_mass=250 -P Integration:t_end=0.002 -P Output:snapshot_interval=0.002"
                          " --out " + run.string() + " --no-plot");
  INFO(r.err);
  REQUIRE(r.status == 0);
  for (const fs::path& input : {run, run / "snapshot_001.hdf5"}) {
    const auto a = gcstream("analyze " + input.string() + " --json -");
    INFO(a.err);
    REQUIRE(a.status == 0);
    const auto sun = nlohmann::json::parse(a.out)["observer"];
    CHECK(sun["name"] == "schoenrich2010");
    const double v_sun = sun["velocity_kms"][1].get<double>();
    CHECK(v_sun == Approx(vc_file + 12.24).epsilon(1e-9));
  }
  // A GalPot file that has gone is one clear error, not an analysis in the wrong galaxy.
  fs::remove(model);
  const auto gone = gcstream("analyze " + run.string());
  CHECK(gone.status != 0);
  CHECK(lines(gone.err) == 1);
  CHECK(gone.err.find(model.string() + ": cannot open the GalPot file") != std::string::npos);
  fs::remove_all(base);
}
