// A run stopped by SIGTERM and restarted ends in the same state as an uninterrupted run.
#include <catch2/catch.hpp>
#include <regex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>
#include <signal.h>
#include <sys/wait.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <hdf5.h>
#include <vector>

#include "io/checkpoint.h"
#include "io/snapshot.h"

namespace fs = std::filesystem;

namespace {

// Runs the quick demo with `args` whole, and again stopped by SIGTERM `sleep_s` seconds
// after its first snapshot (so the stop handler is in place however slow the set-up) and
// restarted; the final snapshots must agree bitwise (same device, deterministic kernels).
void check_restart(const std::string& name, const std::string& args, const std::string& sleep_s) {
  const fs::path base = fs::temp_directory_path() / ("gcstream-restart-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(base);
  fs::create_directories(base);
  const std::string exe = GCSTREAM_EXE;
  const fs::path whole = base / "whole", cut = base / "cut";
  REQUIRE(std::system((exe + " run" + args + " --out " + whole.string() + " > /dev/null").c_str()) == 0);
  // The same run, stopped by SIGTERM part of the way through, then restarted.
  const std::string stop = "(" + exe + " run" + args + " --out " + cut.string() + " > " + (base / "cut.log").string() +
                           " 2>&1 & pid=$!; while [ ! -e " + (cut / "snapshot_000.hdf5").string() +
                           " ] && kill -0 $pid 2>/dev/null; do sleep 0.05; done; sleep " + sleep_s +
                           "; kill -TERM $pid; wait $pid)";
  // Exit status 75: interrupted, with a checkpoint to continue from.
  const int rc = std::system(stop.c_str());
  REQUIRE(WIFEXITED(rc));
  REQUIRE(WEXITSTATUS(rc) == 75);
  REQUIRE(fs::exists(cut / "checkpoint.h5"));
  {
    std::ifstream log(base / "cut.log");
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    INFO(text);
    REQUIRE(text.find("stopped at t =") != std::string::npos);  // it really was interrupted
    REQUIRE(!fs::exists(cut / "snapshot_001.hdf5"));
  }
  REQUIRE(std::system((exe + " run --restart " + cut.string() + " > /dev/null").c_str()) == 0);
  const auto a = gcstream::io::read_snapshot((whole / "snapshot_001.hdf5").string());
  const auto b = gcstream::io::read_snapshot((cut / "snapshot_001.hdf5").string());
  REQUIRE(a.particles.size() == b.particles.size());
  CHECK(a.time == b.time);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.particles.size(); ++i)
    differ += a.particles.pos[i].x != b.particles.pos[i].x || a.particles.vel[i].z != b.particles.vel[i].z;
  std::printf("restart (%s): %zu of %zu particles differ from the uninterrupted run\n", name.c_str(), differ,
              a.particles.size());
  CHECK(differ == 0);
  fs::remove_all(base);
}

}  // namespace

TEST_CASE("SIGTERM writes a checkpoint, --restart continues, and the final state is bitwise the same", "[e2e][restart]") {
  // 1e4 stars and 0.5 Myr steps: long enough that the SIGTERM comes before the end.
  check_restart("fixed", " -P Integration:t_end=0.2 -P Output:snapshot_interval=0.2 -P Output:diagnostics_interval=50"
                " -P Cluster:particle_mass=5 -P Integration:dt_max=0.5 --no-plot",
                "1");
}

TEST_CASE("a block-step run (levels) restarts to the bitwise same state", "[e2e][restart]") {
  // 2500 stars on 4 levels (small eta): the levels must come back from the checkpoint exactly.
  check_restart("block",
                " -P Integration:t_end=0.5 -P Integration:fixed_step=false -P Integration:levels=3"
                " -P Integration:eta=0.03 -P Cluster:particle_mass=20 -P Output:snapshot_interval=0.5"
                " -P Output:diagnostics_interval=50 -P Integration:dt_max=0.5 --no-plot",
                "1");
}

TEST_CASE("a run on long levels restarts to the bitwise same state", "[e2e][restart]") {
  // Steps up to 4 dt_max (0.5 Myr) synchronised every 3 dt_max (diagnostics every 0.375
  // Myr) and every 4: the stop falls between the longest steps' ends, and the
  // checkpoint's levels (counted from the longest step) must come back exactly.
  check_restart("long",
                " -P Integration:t_end=0.2 -P Integration:fixed_step=false -P Integration:levels=1"
                " -P Integration:long_levels=2 -P Integration:dt_max=0.125 -P Integration:eta=0.03"
                " -P Cluster:particle_mass=20 -P Output:snapshot_interval=0.2 -P Output:diagnostics_interval=0.375 --no-plot",
                "1");
}

namespace {

struct Outcome {
  int status = -1;
  std::string log;  // stdout and stderr together
};

Outcome run_gcstream(const std::string& args, const fs::path& log_file) {
  const int rc = std::system((std::string(GCSTREAM_EXE) + " " + args + " > " + log_file.string() + " 2>&1").c_str());
  std::ifstream in(log_file);
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, std::string((std::istreambuf_iterator<char>(in)), {})};
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// Rows of diagnostics.csv as (time_gyr, energy_drift).
std::vector<std::pair<double, double>> diagnostics(const fs::path& dir) {
  std::ifstream in(dir / "diagnostics.csv");
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::pair<double, double>> rows;
  while (std::getline(in, line)) {
    double t = 0, e = 0, drift = 0;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf", &t, &e, &drift) == 3) rows.emplace_back(t, drift);
  }
  return rows;
}

// 2500 stars on 5 block levels with small eta: the checkpoint at 20 Myr has particles
// on levels above 1.
const char* const block_run = " -P Integration:t_end=0.02 -P Integration:fixed_step=false -P Integration:levels=4 -P Integration:dt_max=0.5"
                              " -P Integration:eta=0.03 -P Cluster:particle_mass=20 -P Output:snapshot_interval=0.01"
                              " -P Output:diagnostics_interval=5 --no-plot";

struct RunDirs {
  fs::path base, original;
  explicit RunDirs(const std::string& name)
      : base(fs::temp_directory_path() / ("gcstream-restart-" + name + "-" + std::to_string(::getpid()))),
        original(base / "original") {
    fs::remove_all(base);
    fs::create_directories(base);
  }
  ~RunDirs() { fs::remove_all(base); }
  // A fresh copy of the finished run to restart.
  fs::path copy(const std::string& name) const {
    const fs::path to = base / name;
    fs::copy(original, to, fs::copy_options::recursive);
    return to;
  }
};

}  // namespace

TEST_CASE("a restart may change outputs, t_end and the step hierarchy, whose levels are chosen afresh",
          "[e2e][restart]") {
  const RunDirs d("changes");
  const auto first = run_gcstream(std::string("run") + block_run + " --out " + d.original.string(), d.base / "a.log");
  REQUIRE(first.status == 0);
  const double e_before = diagnostics(d.original).back().second;
  // The force work: 40 steps of 0.5 Myr, each of at most 16 substeps, with particles
  // above level 0 (more than one full evaluation per step) but not all on level 4.
  std::smatch work;
  REQUIRE(std::regex_search(first.log, work, std::regex(R"(force work: (\d+) substeps, \S+ particle forces \(([0-9.]+) full)")));
  const long substeps = std::stol(work[1]);
  const double per_step = std::stod(work[2]);
  INFO(work[0]);
  CHECK(substeps > 40);
  CHECK(substeps <= 40 * 16);
  CHECK(per_step > 1.0);
  CHECK(per_step < 16.0);

  // Fewer levels, a fixed step, a finer or a coarser dt_max, long levels: the continuation from the
  // synchronised checkpoint conserves energy and keeps its clock (diagnostics every 5
  // Myr, then every 2).
  for (const std::string change : {"-P Integration:levels=1", "-P Integration:fixed_step=true",
                                   "-P Integration:dt_max=0.25", "-P Integration:dt_max=1",
                                   "-P Integration:long_levels=2"}) {
    const fs::path dir = d.copy("r" + std::to_string(std::hash<std::string>{}(change)));
    const auto r = run_gcstream("run --restart " + dir.string() + " -P Integration:t_end=0.03 -P Output:diagnostics_interval=2 " + change,
                                d.base / "r.log");
    INFO(change << ": " << r.log);
    REQUIRE(r.status == 0);
    CHECK(r.log.find("restart: " + change.substr(3, change.find('=') - 3)) != std::string::npos);
    const auto rows = diagnostics(dir);
    REQUIRE(rows.size() == 5 + 5);  // 0..20 Myr every 5, then 22..30 every 2
    for (std::size_t k = 5; k < rows.size(); ++k) CHECK(rows[k].first == Approx(0.02 + 0.002 * (k - 4)).margin(1e-9));
    std::printf("restart with %s: energy drift %.2e at 20 Myr, %.2e at 30 Myr\n", change.c_str(), e_before,
                rows.back().second);
    CHECK(std::fabs(rows.back().second) < 1e-6);
    const auto snap = gcstream::io::read_snapshot((dir / "snapshot_003.hdf5").string());
    CHECK(snap.time * 0.977792 == Approx(0.03).epsilon(1e-9));
    bool finite = true;
    for (const auto& x : snap.particles.pos) finite = finite && std::isfinite(x.x) && std::fabs(x.x) < 1e3;
    CHECK(finite);
  }
}

TEST_CASE("a restart refuses, in one line naming the key, what it cannot change", "[e2e][restart]") {
  const RunDirs d("refused");
  REQUIRE(run_gcstream(std::string("run") + block_run + " --out " + d.original.string(), d.base / "a.log").status == 0);
  const std::string checkpoint = read_file(d.original / "checkpoint.h5");
  const std::string csv = read_file(d.original / "diagnostics.csv");
  for (const auto& [change, key] : std::vector<std::pair<std::string, std::string>>{
           {"-P Cluster:mass=1e5", "Cluster:mass"},
           {"-P Orbit:radius=30", "Orbit:radius"},
           {"-P Integration:dt_max=0.3", "Integration:dt_max"},  // 20 Myr is not a multiple of 0.3 Myr
           {"-P Integration:t_end=0.01", "Integration:t_end"}}) {  // before the checkpoint
    const auto r = run_gcstream("run --restart " + d.original.string() + " " + change, d.base / "r.log");
    INFO(change << ": " << r.log);
    CHECK(r.status != 0);
    CHECK(std::count(r.log.begin(), r.log.end(), '\n') == 1);
    CHECK(r.log.find(key) != std::string::npos);
  }
  // Nothing in the run directory changed.
  CHECK(read_file(d.original / "checkpoint.h5") == checkpoint);
  CHECK(read_file(d.original / "diagnostics.csv") == csv);
}

namespace {

// Rewrites the uint8 or uint64 dataset Checkpoint/NAME of `file` through `edit`
// (which may resize it).
template <class T>
void corrupt(const fs::path& file, const char* name, hid_t type, const std::function<void(std::vector<T>&)>& edit) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  REQUIRE(f >= 0);
  const std::string path = std::string("Checkpoint/") + name;
  hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
  REQUIRE(d >= 0);
  const hid_t space = H5Dget_space(d);
  std::vector<T> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  REQUIRE(H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0);
  H5Sclose(space);
  H5Dclose(d);
  edit(v);
  REQUIRE(H5Ldelete(f, path.c_str(), H5P_DEFAULT) >= 0);
  const hsize_t n = v.size();
  const hid_t s = H5Screate_simple(1, &n, nullptr);
  d = H5Dcreate2(f, path.c_str(), type, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  REQUIRE(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0);
  H5Dclose(d);
  H5Sclose(s);
  H5Fclose(f);
}

}  // namespace

TEST_CASE("a corrupted checkpoint is refused with one line and leaves the run directory alone", "[e2e][restart]") {
  const RunDirs d("corrupt");
  REQUIRE(run_gcstream(std::string("run") + block_run + " --out " + d.original.string(), d.base / "a.log").status == 0);
  struct Case {
    const char* what;
    std::function<void(const fs::path&)> damage;
    const char* message;
  };
  const std::vector<Case> cases{
      {"a level above Integration:levels",
       [](const fs::path& f) { corrupt<std::uint8_t>(f, "Levels", H5T_NATIVE_UINT8, [](auto& v) { v[7] = 9; }); },
       "block level 9"},
      {"one level too few",
       [](const fs::path& f) { corrupt<std::uint8_t>(f, "Levels", H5T_NATIVE_UINT8, [](auto& v) { v.pop_back(); }); },
       "Levels has 2499 entries for 2500 particles"},
      {"an order that is not a permutation",
       [](const fs::path& f) { corrupt<std::uint64_t>(f, "Order", H5T_NATIVE_UINT64, [](auto& v) { v[1] = v[0]; }); },
       "not a permutation"},
      {"an order of the wrong length",
       [](const fs::path& f) { corrupt<std::uint64_t>(f, "Order", H5T_NATIVE_UINT64, [](auto& v) { v.push_back(0); }); },
       "Order has 2501 entries"},
  };
  for (const auto& c : cases) {
    const fs::path dir = d.copy(std::to_string(&c - cases.data()));
    c.damage(dir / "checkpoint.h5");
    const std::string checkpoint = read_file(dir / "checkpoint.h5"), csv = read_file(dir / "diagnostics.csv");
    // t_end raised: a restart of a finished run would not read on (it has nothing to do).
    const auto r = run_gcstream("run --restart " + dir.string() + " -P Integration:t_end=0.03", d.base / "r.log");
    INFO(c.what << ": " << r.log);
    CHECK(r.status != 0);
    CHECK(std::count(r.log.begin(), r.log.end(), '\n') == 1);
    CHECK(r.log.find(c.message) != std::string::npos);
    CHECK(read_file(dir / "checkpoint.h5") == checkpoint);
    CHECK(read_file(dir / "diagnostics.csv") == csv);
  }
}

TEST_CASE("a tree-gravity block-step run stopped at t_end and extended ends bitwise as the run done at once",
          "[e2e][restart]") {
  // The relative opening criterion also restores its previous accelerations.
  const std::string opening = GENERATE(as<std::string>{}, "geometric", "relative");
  const RunDirs d("tree-" + opening);
  const std::string args = " -P Gravity:solver=tree -P Gravity:opening=" + opening +
                           " -P Integration:fixed_step=false -P Integration:levels=3"
                           " -P Integration:eta=0.05 -P Cluster:particle_mass=20 -P Output:snapshot_interval=0.02"
                           " -P Output:diagnostics_interval=5 --no-plot";
  const fs::path whole = d.base / "whole", cut = d.base / "cut";
  REQUIRE(run_gcstream("run" + args + " -P Integration:t_end=0.02 --out " + whole.string(), d.base / "w.log").status == 0);
  REQUIRE(run_gcstream("run" + args + " -P Integration:t_end=0.01 --out " + cut.string(), d.base / "c.log").status == 0);
  const auto r = run_gcstream("run --restart " + cut.string() + " -P Integration:t_end=0.02", d.base / "r.log");
  INFO(r.log);
  REQUIRE(r.status == 0);
  CHECK(r.log.find("tree gravity") != std::string::npos);
  const auto a = gcstream::io::read_snapshot((whole / "snapshot_001.hdf5").string());
  const auto b = gcstream::io::read_snapshot((cut / "snapshot_002.hdf5").string());
  REQUIRE(a.particles.size() == b.particles.size());
  CHECK(a.time == b.time);
  auto same = [](const gcstream::Vec3& u, const gcstream::Vec3& v) { return u.x == v.x && u.y == v.y && u.z == v.z; };
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.particles.size(); ++i)
    differ += !same(a.particles.pos[i], b.particles.pos[i]) || !same(a.particles.vel[i], b.particles.vel[i]);
  std::printf("tree restart (%s opening): %zu of %zu particles differ from the uninterrupted run\n", opening.c_str(),
              differ, a.particles.size());
  CHECK(differ == 0);
  CHECK(r.log.find("self-gravity by") == std::string::npos);  // the same solver: nothing to say
  // Another solver from the checkpoint on is said, with the one the run had so far.
  const auto f = run_gcstream("run --restart " + cut.string() + " -P Integration:t_end=0.022 -P Gravity:solver=fmm",
                              d.base / "f.log");
  INFO(f.log);
  REQUIRE(f.status == 0);
  CHECK(f.log.find("restart: self-gravity by the fmm from here on (the run so far: tree; Gravity:solver fmm)") !=
        std::string::npos);
  // A checkpoint written before the solver was recorded: auto's choice of the fmm (here
  // below its usual size) is said as such; the same restart onto the direct sum is not.
  auto cp = gcstream::io::read_checkpoint((cut / "checkpoint.h5").string());
  REQUIRE(cp.integers.erase("ForceSolver") == 1);
  gcstream::io::write_checkpoint(cut.string(), cp);
  const fs::path older = d.base / "older";
  fs::copy(cut, older, fs::copy_options::recursive);
  const auto o = run_gcstream("run --restart " + cut.string() +
                                  " -P Integration:t_end=0.024 -P Gravity:solver=auto -P Gravity:direct_max_particles=10",
                              d.base / "o.log");
  INFO(o.log);
  REQUIRE(o.status == 0);
  CHECK(o.log.find("restart: the run goes on with the fmm, Gravity:solver auto's choice") != std::string::npos);
  CHECK(o.log.find("self-gravity by") == std::string::npos);
  const auto direct =
      run_gcstream("run --restart " + older.string() + " -P Integration:t_end=0.024 -P Gravity:solver=auto", d.base / "d.log");
  INFO(direct.log);
  REQUIRE(direct.status == 0);
  CHECK(direct.log.find("goes on with") == std::string::npos);
}
