// The gcstream program as users and scripts call it.
#include <catch2/catch.hpp>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unistd.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/wait.h>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

#include "e2e/gcstream_process.h"

TEST_CASE("gcstream devices lists devices, also as JSON", "[e2e]") {
  const auto r = gcstream("devices --json -");
  REQUIRE(r.status == 0);
  const auto doc = nlohmann::json::parse(r.out);
  REQUIRE(doc.is_array());
  REQUIRE(!doc.empty());
  CHECK(doc[0].contains("name"));
  CHECK(r.err.find("default") != std::string::npos);  // the table moved to stderr
}

TEST_CASE("gcstream devices --kernels says what each kernel gets, and GCSTREAM_KERNEL_PROFILE=gpu switches it", "[e2e]") {
  const auto table = gcstream("devices --kernels --json -", "GCSTREAM_KERNEL_PROFILE=auto");
  REQUIRE(table.status == 0);
  const auto doc = nlohmann::json::parse(table.out);
  for (const auto& d : doc) {
    INFO(d.dump());
    REQUIRE(d.contains("kernels"));
    for (const char* family : {"entry", "direct", "tree walk", "fmm", "tree scan", "radix sort", "host field", "direct_built"})
      CHECK(d["kernels"].contains(family));
  }
  const auto gpu = gcstream("devices --kernels --json -", "GCSTREAM_KERNEL_PROFILE=gpu");
  REQUIRE(gpu.status == 0);
  for (const auto& d : nlohmann::json::parse(gpu.out)) {
    CHECK(d["kernels"]["entry"] == "gpu");
    CHECK(d["kernels"]["direct_built"].get<std::string>().rfind("tiled(", 0) == 0);
    CHECK(d["kernels"]["tree_built"].get<std::string>().find("group=2x8, wg=64") != std::string::npos);
  }
  const auto bad = gcstream("devices --kernels", "GCSTREAM_KERNEL_PROFILE=fast");
  CHECK(bad.status != 0);
  CHECK(lines(bad.err) == 1);
  CHECK(bad.err.find("GCSTREAM_KERNEL_PROFILE must be auto, cpu or gpu") != std::string::npos);
}

TEST_CASE("an unknown --device is one error line and a non-zero exit", "[e2e]") {
  const auto r = gcstream("bench direct --sizes 64 --device no-such-device");
  CHECK(r.status != 0);
  CHECK(lines(r.err) == 1);
  CHECK(r.err.find("gcstream: error: unknown device 'no-such-device'") == 0);
  const auto r2 = gcstream("bench direct --sizes 64", "GCSTREAM_DEVICE=bogus");
  CHECK(r2.status != 0);
  CHECK(lines(r2.err) == 1);
  CHECK(r2.err.find("GCSTREAM_DEVICE") != std::string::npos);
}

TEST_CASE("no OpenCL platform is one error line and a non-zero exit", "[e2e]") {
  const fs::path empty = fs::temp_directory_path() / "gcstream-no-icd";
  fs::create_directories(empty);
  const auto r = gcstream("devices", "OCL_ICD_VENDORS=" + empty.string());
  CHECK(r.status != 0);
  CHECK(lines(r.err) == 1);
  CHECK(r.err.find("no OpenCL platform") != std::string::npos);
}

TEST_CASE("bench direct reports interactions per second as JSON records", "[e2e]") {
  const auto r = gcstream("bench direct --sizes 1000,2048 --repeats 1 --warmup 0 --cpu-targets 64 --json -");
  REQUIRE(r.status == 0);
  const auto doc = nlohmann::json::parse(r.out);
  REQUIRE(doc.size() == 2);
  CHECK(doc[1]["n"] == 2048);
  CHECK(doc[1]["interactions_per_second"].get<double>() > 0);
  CHECK(doc[1]["cpu_loop_interactions_per_second"].get<double>() > 0);
}

TEST_CASE("run (the main job, shortened) writes snapshots, diagnostics, used parameters and figures", "[e2e][run]") {
  const fs::path dir = fs::temp_directory_path() / ("gcstream-run-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const auto r = gcstream("run -P Integration:t_end=0.02 -P Output:snapshot_interval=0.01 --out " + dir.string() +
                          " --json -");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto doc = nlohmann::json::parse(r.out);
  CHECK(doc["particles"] == 5000);
  CHECK(doc["snapshots"] == 3);
  CHECK(std::fabs(doc["energy_drift"].get<double>()) < 1e-6);
  // Fixed 1 Myr steps: one full evaluation per step.
  CHECK(doc["steps_run"] == 20);
  CHECK(doc["substeps"] == 20);
  CHECK(doc["force_evaluations"] == 20 * 5000);
  CHECK(doc["full_evaluations_per_step"] == Approx(1.0));
  // The step loop's time, split: 20 full evaluations, no subsets, and parts that add up
  // to no more than the loop (the rest is drifts and kicks).
  const auto& t = doc["time_split"];
  CHECK(t["full_evaluations"] == 20);
  CHECK(t["subset_evaluations"] == 0);
  CHECK(t["self_gravity_full_s"].get<double>() > 0);
  CHECK(t["observing_s"].get<double>() > 0);
  CHECK(t["other_s"].get<double>() >= 0);
  CHECK(t["self_gravity_full_s"].get<double>() + t["host_field_s"].get<double>() + t["observing_s"].get<double>() +
            t["checkpoints_s"].get<double>() <= t["loop_s"].get<double>());
  for (const char* f : {"used_parameters.yaml", "diagnostics.csv", "snapshot_000.hdf5", "snapshot_002.hdf5", "checkpoint.h5"})
    CHECK(fs::exists(dir / f));
  // The main job ends with the figures of `gcstream plot`.
  CHECK(doc["figures"]["failed"].empty());
  for (const char* f : {"stream_phi1_phi2.png", "statistics_vs_time.png", "diagnostics.png", "analysis.json"})
    CHECK(fs::exists(dir / "figures" / f));
  // ... says where they are and what to run next (the table goes to stderr with --json -).
  CHECK(r.err.find("figures (gcstream plot " + dir.string() + ") in " + (dir / "figures").string()) != std::string::npos);
  CHECK(r.err.find("\nnext:\n") != std::string::npos);
  CHECK(r.err.find(" analyze " + dir.string()) != std::string::npos);
  CHECK(r.err.find(" run examples/SCo.yaml") != std::string::npos);
  // A second run into the same directory is refused and leaves the first one intact.
  const auto size = fs::file_size(dir / "snapshot_002.hdf5");
  const auto again = gcstream("run -P Integration:t_end=0.02 --out " + dir.string());
  CHECK(again.status != 0);
  CHECK(lines(again.err) == 1);
  CHECK(again.err.find("already holds a run") != std::string::npos);
  CHECK(fs::file_size(dir / "snapshot_002.hdf5") == size);
  fs::remove_all(dir);
}

TEST_CASE("run refuses a missing config, a bad parameter and an unknown device with one line", "[e2e][run]") {
  const auto missing = gcstream("run /no/such/config.yaml");
  CHECK(missing.status != 0);
  CHECK(lines(missing.err) == 1);
  CHECK(missing.err.find("/no/such/config.yaml") != std::string::npos);
  const auto bad = gcstream("run -P Cluster:W0=20");
  CHECK(bad.status != 0);
  CHECK(lines(bad.err) == 1);
  CHECK(bad.err.find("Cluster:W0") != std::string::npos);
  const auto huge = gcstream("run " + std::string(GCSTREAM_SOURCE_DIR) + "/examples/LCo.yaml -P Subhalo:particle_mass=0.01 --out /tmp/gcstream-never-" +
                             std::to_string(::getpid()));
  CHECK(huge.status != 0);
  CHECK(lines(huge.err) == 1);
  CHECK(huge.err.find("more than") != std::string::npos);
  CHECK(!fs::exists("/tmp/gcstream-never-" + std::to_string(::getpid())));
  const fs::path dir = fs::temp_directory_path() / ("gcstream-run-dev-" + std::to_string(::getpid()));
  const auto dev = gcstream("run --device no-such-device --out " + dir.string());
  CHECK(dev.status != 0);
  CHECK(dev.err.find("unknown device 'no-such-device'") != std::string::npos);
  CHECK(!fs::exists(dir));
  fs::remove_all(dir);
}

TEST_CASE("bad options are rejected with a non-zero exit", "[e2e]") {
  CHECK(gcstream("run --no-such-option").status != 0);
  CHECK(gcstream("bench direct --sizes abc").status != 0);
  CHECK(gcstream("no-such-command").status != 0);
}

TEST_CASE("a bad option value is one usage line, exit 2, naming the option and what it takes", "[e2e]") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"suite run /nonexistent --jobs 0", "--jobs: 0 is out of range: it takes a number above 0 (gcstream suite run --help)"},
      {"plot /nonexistent --segment-deg 5,x", "--segment-deg: 'x' is not a number (gcstream plot --help)"},
      {"population /nonexistent --walkers 2", "--walkers: 2 is out of range: it takes a number from 4 to 100000"},
      {"run --no-such-option", "--no-such-option (gcstream run --help)"}};
  for (const auto& [args, text] : cases) {
    const auto r = gcstream(args);
    INFO(args << ": " << r.err);
    CHECK(r.status == 2);
    CHECK(lines(r.err) == 1);
    CHECK_THAT(r.err, Catch::StartsWith("gcstream: usage error: ") && Catch::Contains(text));
    CHECK(r.err.size() < 200);  // no 300-digit range
  }
  CHECK(gcstream("run --help").status == 0);
}

TEST_CASE("potential evaluates the host at given points and reports its rotation curve", "[e2e][potential]") {
  const fs::path pts = fs::temp_directory_path() / ("gcstream-points-" + std::to_string(::getpid()) + ".txt");
  {
    std::ofstream out(pts);
    out << "# R z\n8 0\n8.0 1.0\n60 0\n";
  }
  const auto r = gcstream("potential --points " + pts.string() + " --json -");
  REQUIRE(r.status == 0);
  const auto doc = nlohmann::json::parse(r.out);
  REQUIRE(doc.size() == 3);
  for (const char* key : {"R", "z", "Phi", "aR", "az"}) CHECK(doc[0].contains(key));
  CHECK(doc[0]["v_c"].get<double>() == Approx(222.0).margin(0.5));
  CHECK(doc[1]["az"].get<double>() < 0);  // pulled back to the plane
  const auto rc = gcstream("potential --json -");
  REQUIRE(rc.status == 0);
  CHECK(nlohmann::json::parse(rc.out)["rotation_curve"].size() == 9);
  fs::remove(pts);
}

TEST_CASE("a bad GalPot file or points file is one error line naming the file and line", "[e2e][potential]") {
  const fs::path model = fs::temp_directory_path() / ("gcstream-bad-" + std::to_string(::getpid()) + ".Tpot");
  {
    std::ofstream out(model);
    out << "1\n1e9 -2 0.3 0 0\n0\n";
  }
  const auto r = gcstream("potential --model " + model.string());
  CHECK(r.status != 0);
  CHECK(lines(r.err) == 1);
  CHECK(r.err.find(model.string() + ":2: disk scale length R_d must be > 0") != std::string::npos);
  {
    std::ofstream out(model);
    out << "8 0\n8 zero\n";
  }
  const auto p = gcstream("potential --points " + model.string());
  CHECK(p.status != 0);
  CHECK(lines(p.err) == 1);
  CHECK(p.err.find(":2: expected two numbers") != std::string::npos);
  fs::remove(model);
}

TEST_CASE("bench tree reports every solver side by side as JSON records, on a cusp or a core", "[e2e][tree]") {
  // M0 = 1e6: the King GC and 1327 subhalo particles, small enough for a test.
  const std::string small = "bench tree --sizes 1e6 --thetas 0.9 --sample 200 --repeats 1 --warmup 0 --json - ";
  const auto r = gcstream(small + "--gamma 0 --solvers tree,fmm --fmm-thetas 0.5 --fmm-target-thetas 1,0.3 --alphas 0.02");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.find("Dehnen gamma=0 subhalo") != std::string::npos);
  const auto doc = nlohmann::json::parse(r.out);
  REQUIRE(doc.size() == 4);  // tree geometric, tree relative, fmm at two target thetas
  CHECK(doc[0]["solver"] == "tree");
  CHECK(doc[0]["opening"] == "geometric");
  CHECK(doc[1]["opening"] == "relative");
  CHECK(doc[1]["alpha"] == Approx(0.02));
  CHECK(doc[2]["solver"] == "fmm");
  CHECK(doc[2]["target_theta"] == Approx(1.0));
  CHECK(doc[3]["target_theta"] == Approx(0.3));
  // A tighter target theta takes more cell interactions (sources deferred to smaller targets).
  CHECK(doc[3]["cell_interactions_per_particle"].get<double>() > doc[2]["cell_interactions_per_particle"].get<double>());
  for (const auto& rec : doc) {
    INFO(rec.dump());
    CHECK(rec["subhalo_gamma"] == 0.0);
    CHECK(rec["n"] == 11327);
    CHECK(rec["interactions_per_particle"].get<double>() > 0);
    CHECK(rec["median_error"].get<double>() > 0);
    CHECK(rec["median_error"].get<double>() < 2e-3);
    CHECK(rec["p99_error"].get<double>() < 2e-2);
  }
  const auto cusp = gcstream(small + "--gamma 1 --solvers tree");
  REQUIRE(cusp.status == 0);
  // Another body: the same solvers, other errors.
  CHECK(nlohmann::json::parse(cusp.out)[0]["median_error"] != doc[0]["median_error"]);
  const auto bad = gcstream("bench tree --sizes 1e6 --gamma 3");
  CHECK(bad.status != 0);
  CHECK(bad.err.find("--gamma") != std::string::npos);
}

TEST_CASE("bench host-field reports evaluations per second as JSON records", "[e2e][potential]") {
  const auto r = gcstream("bench host-field --sizes 1000,5000 --repeats 1 --warmup 0 --json -");
  REQUIRE(r.status == 0);
  const auto doc = nlohmann::json::parse(r.out);
  REQUIRE(doc.size() == 2);
  CHECK(doc[1]["n"] == 5000);
  CHECK(doc[1]["evaluations_per_second"].get<double>() > 0);
}

TEST_CASE("analyze and plot a run directory, and refuse bad input with one line", "[e2e][analysis]") {
  const fs::path dir = fs::temp_directory_path() / ("gcstream-analyze-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  REQUIRE(gcstream("run -P Integration:t_end=0.02 -P Output:snapshot_interval=0.01 --no-plot --out " + dir.string()).status == 0);
  CHECK(!fs::exists(dir / "figures"));
  const auto a = gcstream("analyze " + dir.string() + " --segment-deg 5,10 --json -");
  INFO(a.err);
  REQUIRE(a.status == 0);
  const auto doc = nlohmann::json::parse(a.out);
  REQUIRE(doc["snapshots"].size() == 3);
  for (const char* key : {"w_pc", "w_pc_err", "sigma_lz", "sigma_lz_err", "sigma_vlos", "sigma_vlos_err"})
    CHECK(doc["snapshots"][2].contains(key));
  CHECK(doc.contains("time_series"));
  for (const char* key : {"w_narrow_pc", "w_cocoon_pc", "f_cocoon"}) CHECK(doc["snapshots"][2].contains(key));
  CHECK(doc["snapshots"][2]["definition"] == "plain");
  const auto clipped = gcstream("analyze " + dir.string() + "/snapshot_002.hdf5 --clip 4 --segment-kpc 1,2 --json -");
  INFO(clipped.err);
  REQUIRE(clipped.status == 0);
  const auto cdoc = nlohmann::json::parse(clipped.out);
  CHECK(cdoc["options"]["definition"] == "clipped 4 sigma");
  CHECK(cdoc["options"]["segment_kpc"] == nlohmann::json::array({1.0, 2.0}));
  CHECK(cdoc["snapshots"][0]["definition"] == "clipped 4 sigma");
  const auto p = gcstream("plot " + dir.string());
  INFO(p.err);
  CHECK(p.status == 0);
  for (const char* png : {"stream_phi1_phi2.png", "transverse_profiles.png", "counts_phi1.png", "statistics_vs_time.png",
                          "diagnostics.png"})
    CHECK(fs::exists(dir / "figures" / png));
  const auto bad = gcstream("analyze /no/such/snapshot.hdf5");
  CHECK(bad.status != 0);
  CHECK(lines(bad.err) == 1);
  // The benchmark of the same analysis: its time as a figure, not a test.
  const auto bench = gcstream("bench analyze " + dir.string() + "/snapshot_002.hdf5 --segment-deg 5,10 --repeats 2 --json -");
  INFO(bench.err);
  REQUIRE(bench.status == 0);
  const auto bdoc = nlohmann::json::parse(bench.out);
  REQUIRE(bdoc.size() == 1);
  CHECK(bdoc[0]["benchmark"] == "analyze");
  CHECK(bdoc[0]["n"] == 5000);
  CHECK(bdoc[0]["n_stream"] == doc["snapshots"][2]["n_stream"]);
  CHECK(bdoc[0]["seconds"].get<double>() > 0);
  CHECK(bdoc[0]["repeats"] == 2);
  const auto bench_dir = gcstream("bench analyze " + dir.string());
  CHECK(bench_dir.status != 0);
  CHECK(lines(bench_dir.err) == 1);
  CHECK(bench_dir.err.find("is not a snapshot file") != std::string::npos);
  fs::remove_all(dir);
}
