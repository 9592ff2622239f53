// gcstream convert's text outputs: the CSV table and NEMO's ASCII format read back to
// the snapshot's values (the Python test checks the same against h5py and the CLI).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/snapshot_text.h"
#include "units.h"

namespace fs = std::filesystem;
using namespace gcstream;

namespace {

io::Snapshot small_snapshot() {
  io::Snapshot s;
  const io::Component kinds[] = {io::Component::dark_matter, io::Component::stellar_halo, io::Component::cluster};
  for (int i = 0; i < 6; ++i) {
    const double a = i + 1;
    s.particles.push_back({a / 3.0, -a / 7.0, 1e-300 * a}, {a * 0.1, -1.0 / a, 2e5 / 3.0}, 750.0 / a, 0.02 / a);
    s.ids.push_back((std::uint64_t(1) << 40) + i);
    s.components.push_back(kinds[i % 3]);
  }
  s.time = 8.0 / 0.977792;
  return s;
}

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("gcstream-text-" + std::to_string(::getpid()) + "-" + name);
}

}  // namespace

TEST_CASE("snapshot as CSV reads back to the same doubles", "[io][snapshot][convert]") {
  const io::Snapshot s = small_snapshot();
  const fs::path path = temp_file("snap.csv");
  io::write_snapshot_csv(path.string(), s);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  CHECK(line == "id,type,x_kpc,y_kpc,z_kpc,vx_kms,vy_kms,vz_kms,mass_msun,softening_kpc");
  std::size_t i = 0;
  for (; std::getline(in, line); ++i) {
    REQUIRE(i < s.particles.size());
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream row(line);
    unsigned long long id = 0;
    unsigned type = 0;
    double x, y, z, vx, vy, vz, m, eps;
    row >> id >> type >> x >> y >> z >> vx >> vy >> vz >> m >> eps;
    REQUIRE(row);
    CHECK(id == s.ids[i]);
    CHECK(type == static_cast<unsigned>(s.components[i]));
    CHECK((x == s.particles.pos[i].x && y == s.particles.pos[i].y && z == s.particles.pos[i].z));
    CHECK((vx == s.particles.vel[i].x && vy == s.particles.vel[i].y && vz == s.particles.vel[i].z));
    CHECK(m == s.particles.mass[i]);
    CHECK(eps == s.particles.softening[i]);
  }
  CHECK(i == s.particles.size());
  fs::remove(path);
}

TEST_CASE("snapshot in NEMO's ASCII format: N, 3, time, masses * G, positions, velocities", "[io][snapshot][convert]") {
  const io::Snapshot s = small_snapshot();
  const fs::path path = temp_file("snap.atos");
  io::write_snapshot_nemo_ascii(path.string(), s);
  std::ifstream in(path);
  std::size_t n = 0;
  int ndim = 0;
  double time = 0;
  in >> n >> ndim >> time;
  REQUIRE(n == s.particles.size());
  CHECK(ndim == 3);
  CHECK(time == s.time);
  for (std::size_t i = 0; i < n; ++i) {
    double m = 0;
    in >> m;
    CHECK(m == Approx(s.particles.mass[i] * units::G).epsilon(1e-15));
  }
  for (std::size_t i = 0; i < n; ++i) {
    double x, y, z;
    in >> x >> y >> z;
    CHECK((x == s.particles.pos[i].x && y == s.particles.pos[i].y && z == s.particles.pos[i].z));
  }
  for (std::size_t i = 0; i < n; ++i) {
    double x, y, z;
    in >> x >> y >> z;
    CHECK((x == s.particles.vel[i].x && y == s.particles.vel[i].y && z == s.particles.vel[i].z));
  }
  REQUIRE(in);
  double extra;
  CHECK(!(in >> extra));  // nothing after the velocities
  fs::remove(path);
}

TEST_CASE("text snapshot into a missing directory is one error line", "[io][snapshot][convert]") {
  const std::string path = "/no/such/dir/snap.csv";
  try {
    io::write_snapshot_csv(path, small_snapshot());
    FAIL("no error");
  } catch (const std::runtime_error& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains(path) && Catch::Contains("does not exist"));
  }
}
