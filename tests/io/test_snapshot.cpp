// Snapshots (GADGET-4 HDF5 layout) and checkpoints: round trips, atomic replacement,
// files from other codes, error messages, and the layout as h5py sees it.
#include <hdf5.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <string>

#include "gcstream_version.h"
#include "io/checkpoint.h"
#include "io/snapshot.h"
#include "units.h"

namespace fs = std::filesystem;
using namespace gcstream;
using io::Component;

namespace {

// A fresh directory, removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    static int counter = 0;
    path = fs::temp_directory_path() /
           ("gcstream-io-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path, fs::perms::owner_all, ec);
    fs::remove_all(path, ec);
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

// Values that only survive a bitwise-exact round trip: thirds, tiny and signed zeros.
io::Snapshot make_snapshot(std::size_t n_dm, std::size_t n_halo, std::size_t n_gc) {
  io::Snapshot s;
  auto add = [&](std::size_t n, Component k, double m, double eps) {
    for (std::size_t i = 0; i < n; ++i) {
      const double a = static_cast<double>(s.ids.size() + 1);
      s.particles.push_back({a / 3.0, -a / 7.0, i == 0 ? -0.0 : 1e-300 * a}, {a * 0.1, std::sqrt(a), -a / 11.0},
                            m * (1 + a / 13.0), eps);
      s.ids.push_back(1000 * static_cast<std::uint64_t>(k) + i + (std::uint64_t(1) << 40));
      s.components.push_back(k);
    }
  };
  add(n_dm, Component::dark_matter, 3.3e4, 0.1);
  add(n_halo, Component::stellar_halo, 17.0 / 3.0, 0.03);
  add(n_gc, Component::cluster, 2.0 / 3.0, 1e-3);
  s.time = 8.0 / 0.977792;
  s.parameters = {{"Subhalo:model", "SCu"}, {"Orbit:r_p", "0.5"}, {"Integration:eta", "0.025"}, {"Seed:seed", "42"}};
  return s;
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// Masses bitwise, or (snapshots store them in GADGET's 1e10 Msun) within one ulp.
enum class MassMatch { bitwise, within_one_ulp };

void require_identical(const io::Snapshot& a, const io::Snapshot& b, MassMatch mass = MassMatch::bitwise) {
  REQUIRE(same_bytes(a.particles.pos, b.particles.pos));
  REQUIRE(same_bytes(a.particles.vel, b.particles.vel));
  if (mass == MassMatch::bitwise) {
    REQUIRE(same_bytes(a.particles.mass, b.particles.mass));
  } else {
    REQUIRE(a.particles.mass.size() == b.particles.mass.size());
    for (std::size_t i = 0; i < a.particles.mass.size(); ++i) {
      const double m = a.particles.mass[i];
      INFO("particle " << i << ": " << m << " read back as " << b.particles.mass[i]);
      REQUIRE((b.particles.mass[i] == m || b.particles.mass[i] == std::nextafter(m, 0.0) ||
               b.particles.mass[i] == std::nextafter(m, 2 * m)));
    }
  }
  REQUIRE(same_bytes(a.particles.softening, b.particles.softening));
  REQUIRE(a.ids == b.ids);
  REQUIRE(a.components == b.components);
  REQUIRE(std::memcmp(&a.time, &b.time, sizeof(double)) == 0);
  REQUIRE(a.parameters == b.parameters);
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

// --- a small HDF5 writer for "another code's" files -----------------------------

void attr(hid_t obj, const char* name, hid_t type, const void* v, hsize_t n = 0) {
  hid_t space = n ? H5Screate_simple(1, &n, nullptr) : H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  REQUIRE(a >= 0);
  REQUIRE(H5Awrite(a, type, v) >= 0);
  H5Aclose(a);
  H5Sclose(space);
}

void dataset(hid_t g, const char* name, hid_t type, const void* v, hsize_t n, hsize_t cols) {
  hsize_t dims[2] = {n, cols};
  hid_t space = H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr);
  hid_t d = H5Dcreate2(g, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  REQUIRE(d >= 0);
  REQUIRE(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) >= 0);
  H5Dclose(d);
  H5Sclose(space);
}

// GADGET-style: float32 coordinates and velocities, uint32 IDs, PartType1 masses in
// the MassTable, no Softening; masses in 1e10 Msun; GADGET-4 softening parameters.
// `n_vel1` != 4 makes the PartType1 lengths inconsistent; `with_units` false leaves the
// unit attributes out (GADGET-2 files often have none).
void write_gadget_file(const std::string& path, hsize_t n_vel1 = 4, bool with_units = true) {
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  REQUIRE(f >= 0);
  hid_t h = H5Gcreate2(f, "Header", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const std::int32_t npart[6] = {0, 4, 0, 0, 3, 0};
  const double mass_table[6] = {0, 2e-5, 0, 0, 0, 0};
  const double time = 0.5;
  const std::int32_t one = 1;
  attr(h, "NumPart_ThisFile", H5T_NATIVE_INT32, npart, 6);
  attr(h, "NumPart_Total", H5T_NATIVE_INT32, npart, 6);
  attr(h, "MassTable", H5T_NATIVE_DOUBLE, mass_table, 6);
  attr(h, "Time", H5T_NATIVE_DOUBLE, &time);
  attr(h, "NumFilesPerSnapshot", H5T_NATIVE_INT32, &one);
  H5Gclose(h);

  hid_t p = H5Gcreate2(f, "Parameters", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const double L = units::length_in_cm, M = 1e10 * units::mass_in_g, V = 1e5, eps0 = 0.05;
  const std::int32_t cls = 0;
  if (with_units) {
    attr(p, "UnitLength_in_cm", H5T_NATIVE_DOUBLE, &L);
    attr(p, "UnitMass_in_g", H5T_NATIVE_DOUBLE, &M);
    attr(p, "UnitVelocity_in_cm_per_s", H5T_NATIVE_DOUBLE, &V);
  }
  attr(p, "SofteningClassOfPartType1", H5T_NATIVE_INT32, &cls);
  attr(p, "SofteningMaxPhysClass0", H5T_NATIVE_DOUBLE, &eps0);
  H5Gclose(p);

  const float x1[12] = {1.5f, 2, 3, -1, 0.25f, 7, 8, 9, 10, 11, 12, 13};
  const std::uint32_t id1[4] = {11, 12, 13, 4000000000u};
  hid_t g1 = H5Gcreate2(f, "PartType1", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  dataset(g1, "Coordinates", H5T_NATIVE_FLOAT, x1, 4, 3);
  dataset(g1, "Velocities", H5T_NATIVE_FLOAT, x1, n_vel1, 3);
  dataset(g1, "ParticleIDs", H5T_NATIVE_UINT32, id1, 4, 1);
  H5Gclose(g1);

  const float x4[9] = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f, 0.9f};
  const float m4[3] = {1e-10f, 2e-10f, 3e-10f};
  const std::uint32_t id4[3] = {1, 2, 3};
  hid_t g4 = H5Gcreate2(f, "PartType4", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  dataset(g4, "Coordinates", H5T_NATIVE_FLOAT, x4, 3, 3);
  dataset(g4, "Velocities", H5T_NATIVE_FLOAT, x4, 3, 3);
  dataset(g4, "Masses", H5T_NATIVE_FLOAT, m4, 3, 1);
  dataset(g4, "ParticleIDs", H5T_NATIVE_UINT32, id4, 3, 1);
  H5Gclose(g4);
  REQUIRE(H5Fclose(f) >= 0);
}

bool has_attribute(hid_t file, const char* group, const char* name) {
  hid_t g = H5Gopen2(file, group, H5P_DEFAULT);
  if (g < 0) return false;
  const bool yes = H5Aexists(g, name) > 0;
  H5Gclose(g);
  return yes;
}

std::vector<std::string> leftovers(const fs::path& dir, const std::string& keep) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != keep) names.push_back(e.path().filename().string());
  return names;
}

}  // namespace

TEST_CASE("snapshot round trip is bitwise identical", "[io][snapshot]") {
  TempDir dir;
  for (auto [n_dm, n_halo, n_gc] : {std::array<std::size_t, 3>{5, 0, 7}, {3, 4, 2}, {0, 0, 9}}) {
    INFO("N = " << n_dm << ", " << n_halo << ", " << n_gc);
    const io::Snapshot s = make_snapshot(n_dm, n_halo, n_gc);
    const std::string path = dir / "snap.h5";
    io::write_snapshot(path, s);
    const io::Snapshot r = io::read_snapshot(path);
    require_identical(s, r, MassMatch::within_one_ulp);
    CHECK(r.notes.empty());

    hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(f >= 0);
    // Groups only for present types (an empty type is written as no group, count 0).
    CHECK((H5Lexists(f, "PartType1", H5P_DEFAULT) > 0) == (n_dm > 0));
    CHECK((H5Lexists(f, "PartType3", H5P_DEFAULT) > 0) == (n_halo > 0));
    CHECK((H5Lexists(f, "PartType4", H5P_DEFAULT) > 0) == (n_gc > 0));
    for (const char* a : {"NumPart_ThisFile", "NumPart_Total", "NumPart_Total_HighWord", "MassTable", "Time", "Time_Gyr",
                          "Redshift", "BoxSize", "NumFilesPerSnapshot", "Omega0", "OmegaLambda", "HubbleParam",
                          "Flag_DoublePrecision"})
      CHECK(has_attribute(f, "Header", a));
    for (const char* a : {"UnitLength_in_cm", "UnitMass_in_g", "UnitVelocity_in_cm_per_s", "UnitTime_in_s"})
      CHECK(has_attribute(f, "Units", a));
    for (const char* a : {"Code", "CodeVersion", "G", "Subhalo:model"}) CHECK(has_attribute(f, "Parameters", a));
    H5Fclose(f);
  }
}

namespace {

double attribute_number(hid_t obj, const char* name) {
  double v = std::numeric_limits<double>::quiet_NaN();
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  if (a < 0) return v;
  H5Aread(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  return v;
}

double attribute_number(hid_t file, const std::string& object, const char* name) {
  hid_t o = H5Oopen(file, object.c_str(), H5P_DEFAULT);
  if (o < 0) return std::numeric_limits<double>::quiet_NaN();
  const double v = attribute_number(o, name);
  H5Oclose(o);
  return v;
}

}  // namespace

TEST_CASE("snapshot metadata is GADGET-4's: no cosmology, units, Time_GYR, softening classes", "[io][snapshot]") {
  TempDir dir;
  io::Snapshot s = make_snapshot(3, 4, 2);
  s.particles.softening[3] = 0.5;  // PartType3 no longer has one softening: no class for it
  const std::string path = dir / "snap.h5";
  io::write_snapshot(path, s);
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  CHECK(attribute_number(f, "Parameters", "HubbleParam") == 1.0);
  for (const char* zero : {"Omega0", "OmegaLambda", "OmegaBaryon", "BoxSize", "ComovingIntegrationOn"})
    CHECK(attribute_number(f, "Parameters", zero) == 0.0);
  CHECK(attribute_number(f, "Parameters", "UnitLength_in_cm") == units::length_in_cm);
  CHECK(attribute_number(f, "Parameters", "UnitVelocity_in_cm_per_s") == units::velocity_in_cm_per_s);
  // GADGET's default mass unit, 1e10 Msun, in Units and Parameters alike (yt assumes it).
  CHECK(attribute_number(f, "Parameters", "UnitMass_in_g") == 1e10 * units::mass_in_g);
  CHECK(attribute_number(f, "Units", "UnitMass_in_g") == 1e10 * units::mass_in_g);
  CHECK(attribute_number(f, "Parameters", "Time_GYR") == Approx(8.0).epsilon(1e-15));
  CHECK(attribute_number(f, "Parameters", "SofteningClassOfPartType1") == 1);
  CHECK(attribute_number(f, "Parameters", "SofteningMaxPhysClass1") == 0.1);
  CHECK(attribute_number(f, "Parameters", "SofteningComovingClass1") == 0.1);
  CHECK(attribute_number(f, "Parameters", "SofteningClassOfPartType4") == 4);
  CHECK(attribute_number(f, "Parameters", "SofteningMaxPhysClass4") == 1e-3);
  CHECK(std::isnan(attribute_number(f, "Parameters", "SofteningClassOfPartType3")));
  CHECK(std::isnan(attribute_number(f, "Parameters", "SofteningClassOfPartType0")));  // no such type
  // Per-dataset scaling: a and h exponents 0, the unit's exponents and its cgs value.
  struct Expect {
    const char* name;
    double length, mass, velocity, to_cgs;
  };
  for (const Expect& e : {Expect{"Coordinates", 1, 0, 0, units::length_in_cm}, {"Velocities", 0, 0, 1, 1e5},
                          {"Masses", 0, 1, 0, 1e10 * units::mass_in_g}, {"Softening", 1, 0, 0, units::length_in_cm},
                          {"ParticleIDs", 0, 0, 0, 1}, {"ComponentID", 0, 0, 0, 1}}) {
    const std::string ds = std::string("PartType4/") + e.name;
    INFO(ds);
    CHECK(attribute_number(f, ds, "a_scaling") == 0);
    CHECK(attribute_number(f, ds, "h_scaling") == 0);
    CHECK(attribute_number(f, ds, "length_scaling") == e.length);
    CHECK(attribute_number(f, ds, "mass_scaling") == e.mass);
    CHECK(attribute_number(f, ds, "velocity_scaling") == e.velocity);
    CHECK(attribute_number(f, ds, "to_cgs") == e.to_cgs);
    CHECK(attribute_number(f, ds, "CGSConversionFactor") == e.to_cgs);  // EAGLE's names, for pynbody
    CHECK(attribute_number(f, ds, "aexp-scale-exponent") == 0);
    CHECK(attribute_number(f, ds, "h-scale-exponent") == 0);
  }
  // The stored masses are in 1e10 Msun.
  hid_t d = H5Dopen2(f, "PartType4/Masses", H5P_DEFAULT);
  std::vector<double> m(2);
  REQUIRE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, m.data()) >= 0);
  H5Dclose(d);
  CHECK(m[1] == Approx(s.particles.mass[8] / 1e10).epsilon(1e-15));
  H5Fclose(f);

  // The metadata is not read back as run parameters, and cannot be given as one.
  const io::Snapshot r = io::read_snapshot(path);
  CHECK(r.parameters == s.parameters);
  for (const char* key : {"HubbleParam", "Time_GYR", "SofteningClassOfPartType1", "UnitMass_in_g"}) {
    io::Snapshot bad = s;
    bad.parameters.emplace_back(key, "1");
    CHECK_THAT(error_of([&] { io::write_snapshot(path, bad); }), Catch::Contains("reserved"));
  }
}

TEST_CASE("snapshots written before the GADGET-4 metadata still read back bitwise", "[io][snapshot]") {
  // Written by make_snapshot(3, 4, 2) and io::write_snapshot at commit 1b30997 (main,
  // before this layout change): masses in Msun, no Parameters metadata.
  const std::string path = (fs::path(__FILE__).parent_path() / "data" / "snapshot_before_gadget4_metadata.hdf5").string();
  REQUIRE(fs::exists(path));
  const io::Snapshot r = io::read_snapshot(path);
  require_identical(make_snapshot(3, 4, 2), r);
  CHECK(r.notes.empty());
}

TEST_CASE("snapshot replaces an existing file only when complete", "[io][snapshot]") {
  TempDir dir;
  const std::string path = dir / "snap.h5";
  io::write_snapshot(path, make_snapshot(3, 0, 2));
  const std::string before = file_bytes(path);

  SECTION("invalid snapshot") {
    io::Snapshot bad = make_snapshot(3, 0, 2);
    bad.ids.pop_back();
    const std::string msg = error_of([&] { io::write_snapshot(path, bad); });
    CHECK_THAT(msg, Catch::Contains(path) && Catch::Contains("inconsistent lengths"));
  }
  SECTION("write fails half-way (file size limit, works as root too)") {
    rlimit old{};
    REQUIRE(::getrlimit(RLIMIT_FSIZE, &old) == 0);
    auto old_handler = ::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of a signal
    rlimit small = old;
    small.rlim_cur = 64 * 1024;
    REQUIRE(::setrlimit(RLIMIT_FSIZE, &small) == 0);
    std::string msg = error_of([&] { io::write_snapshot(path, make_snapshot(20000, 0, 100)); });
    ::setrlimit(RLIMIT_FSIZE, &old);
    ::signal(SIGXFSZ, old_handler);
    CHECK_THAT(msg, Catch::Contains("cannot write snapshot '" + path + "'"));
    CHECK(msg.find('\n') == std::string::npos);
  }
  SECTION("unwritable directory") {
    if (::geteuid() == 0) {
      WARN("running as root: directory permissions do not stop writes; covered by the size-limit section");
    } else {
      fs::permissions(dir.path, fs::perms::owner_read | fs::perms::owner_exec);
      const std::string msg = error_of([&] { io::write_snapshot(path, make_snapshot(4, 0, 4)); });
      fs::permissions(dir.path, fs::perms::owner_all);
      CHECK_THAT(msg, Catch::Contains("not writable"));
    }
  }
  CHECK(file_bytes(path) == before);
  CHECK(leftovers(dir.path, "snap.h5").empty());  // no temporary left behind

  // And a successful write does replace it.
  io::write_snapshot(path, make_snapshot(1, 1, 1));
  CHECK(io::read_snapshot(path).ids.size() == 3);
}

TEST_CASE("snapshot reads a GADGET-style file from another code", "[io][snapshot]") {
  TempDir dir;
  const std::string path = dir / "gadget.hdf5";
  write_gadget_file(path);
  const io::Snapshot s = io::read_snapshot(path);
  REQUIRE(s.particles.size() == 7);
  // PartType1 first, then PartType4, file order within each.
  CHECK(s.ids == std::vector<std::uint64_t>{11, 12, 13, 4000000000u, 1, 2, 3});
  const Component dm = Component::dark_matter, gc = Component::cluster;
  CHECK(s.components == std::vector<Component>{dm, dm, dm, dm, gc, gc, gc});
  CHECK(s.particles.pos[0].x == 1.5);
  CHECK(s.particles.pos[1].y == 0.25);
  CHECK(s.particles.pos[4].x == static_cast<double>(0.1f));
  CHECK(s.particles.vel[3].z == 13.0);
  CHECK(s.particles.mass[0] == Approx(2e5));                       // MassTable * 1e10 Msun
  CHECK(s.particles.mass[6] == Approx(3.0).epsilon(1e-6));        // float Masses * 1e10 Msun
  CHECK(s.particles.softening[0] == Approx(0.05));                  // SofteningMaxPhysClass0
  CHECK(s.particles.softening[5] == 0.0);                           // no default for type 4
  CHECK(s.time == Approx(0.5));
  CHECK(s.notes.size() == 2);
  // GADGET-4's metadata is not taken as run parameters.
  CHECK(s.parameters.empty());
}

namespace {

void scalar_attr(hid_t obj, const char* name, double v) { attr(obj, name, H5T_NATIVE_DOUBLE, &v); }

void set_attr(const std::string& path, const char* object, const char* name, double v) {
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  REQUIRE(f >= 0);
  hid_t o = H5Oopen(f, object, H5P_DEFAULT);
  REQUIRE(o >= 0);
  if (H5Aexists(o, name) > 0) H5Adelete(o, name);
  scalar_attr(o, name, v);
  H5Oclose(o);
  REQUIRE(H5Fclose(f) >= 0);
}

// A comoving GADGET-4 snapshot at a = 0.5 with h = 0.7: coordinates in kpc/h
// (comoving), velocities sqrt(a) dx/dt, masses 1e10 Msun/h; per-dataset exponents
// as GADGET-4 writes them when `with_scaling`.
void write_comoving_file(const std::string& path, bool with_scaling) {
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  REQUIRE(f >= 0);
  hid_t h = H5Gcreate2(f, "Header", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const std::int32_t npart[6] = {0, 2, 0, 0, 0, 0};
  const double mass_table[6] = {0, 0, 0, 0, 0, 0};
  attr(h, "NumPart_ThisFile", H5T_NATIVE_INT32, npart, 6);
  attr(h, "MassTable", H5T_NATIVE_DOUBLE, mass_table, 6);
  scalar_attr(h, "Time", 0.5);
  scalar_attr(h, "Redshift", 1.0);
  H5Gclose(h);
  hid_t p = H5Gcreate2(f, "Parameters", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const std::int32_t on = 1;
  attr(p, "ComovingIntegrationOn", H5T_NATIVE_INT32, &on);
  scalar_attr(p, "HubbleParam", 0.7);
  scalar_attr(p, "Omega0", 0.3);
  scalar_attr(p, "OmegaLambda", 0.7);
  scalar_attr(p, "UnitLength_in_cm", units::length_in_cm);
  scalar_attr(p, "UnitMass_in_g", 1e10 * units::mass_in_g);
  scalar_attr(p, "UnitVelocity_in_cm_per_s", 1e5);
  const std::int32_t cls = 0;
  attr(p, "SofteningClassOfPartType1", H5T_NATIVE_INT32, &cls);
  scalar_attr(p, "SofteningComovingClass0", 0.1);
  scalar_attr(p, "SofteningMaxPhysClass0", 0.02);
  H5Gclose(p);
  hid_t g = H5Gcreate2(f, "PartType1", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const double x[6] = {7, 14, 21, -7, 0, 3.5}, v[6] = {1, 2, 3, 4, 5, 6}, m[2] = {7e-5, 1.4e-4};
  const std::uint64_t ids[2] = {1, 2};
  dataset(g, "Coordinates", H5T_NATIVE_DOUBLE, x, 2, 3);
  dataset(g, "Velocities", H5T_NATIVE_DOUBLE, v, 2, 3);
  dataset(g, "Masses", H5T_NATIVE_DOUBLE, m, 2, 1);
  dataset(g, "ParticleIDs", H5T_NATIVE_UINT64, ids, 2, 1);
  if (with_scaling) {
    struct E {
      const char* name;
      double a, h;
    };
    for (const E& e : {E{"Coordinates", 1, -1}, {"Velocities", 0.5, 0}, {"Masses", 0, -1}}) {
      hid_t d = H5Dopen2(g, e.name, H5P_DEFAULT);
      scalar_attr(d, "a_scaling", e.a);
      scalar_attr(d, "h_scaling", e.h);
      H5Dclose(d);
    }
  }
  H5Gclose(g);
  REQUIRE(H5Fclose(f) >= 0);
}

}  // namespace

TEST_CASE("snapshots from another code with HubbleParam != 1 or a scale factor", "[io][snapshot]") {
  TempDir dir;
  const std::string path = dir / "comoving.hdf5";

  SECTION("comoving with GADGET-4's a_scaling/h_scaling: made physical") {
    write_comoving_file(path, true);
    const io::Snapshot s = io::read_snapshot(path);
    REQUIRE(s.particles.size() == 2);
    // x a / h: 7 kpc/h comoving at a = 0.5, h = 0.7 is 5 kpc.
    CHECK(s.particles.pos[0].x == Approx(5.0).epsilon(1e-14));
    CHECK(s.particles.pos[1].z == Approx(2.5).epsilon(1e-14));
    CHECK(s.particles.vel[0].y == Approx(2 * std::sqrt(0.5)).epsilon(1e-14));  // sqrt(a) u
    CHECK(s.particles.mass[0] == Approx(1e6).epsilon(1e-14));                   // 7e-5 1e10 / 0.7
    // min(comoving eps * a, max physical) / h = min(0.05, 0.02) / 0.7.
    CHECK(s.particles.softening[0] == Approx(0.02 / 0.7).epsilon(1e-14));
    CHECK(s.time == 0);  // Header/Time is the scale factor
    std::string all;
    for (const auto& n : s.notes) all += n + "\n";
    CHECK_THAT(all, Catch::Contains("a = 0.5") && Catch::Contains("h = 0.7") && Catch::Contains("time set to 0"));
  }
  SECTION("comoving without per-dataset exponents: refused with one line") {
    write_comoving_file(path, false);
    const std::string msg = error_of([&] { io::read_snapshot(path); });
    CHECK_THAT(msg, Catch::Contains(path) && Catch::Contains("comoving snapshot") &&
                        Catch::Contains("PartType1/Coordinates has no a_scaling/h_scaling"));
    CHECK(msg.find('\n') == std::string::npos);
  }
  SECTION("not comoving (ComovingIntegrationOn = 0), HubbleParam 0.7: values as stored, with a note") {
    write_comoving_file(path, true);
    set_attr(path, "Parameters", "ComovingIntegrationOn", 0);
    const io::Snapshot s = io::read_snapshot(path);
    CHECK(s.particles.pos[0].x == 7.0);
    CHECK(s.particles.mass[0] == Approx(7e5).epsilon(1e-14));
    CHECK(s.particles.softening[0] == 0.02);  // SofteningMaxPhysClass0
    CHECK(s.time == 0.5);
    REQUIRE(!s.notes.empty());
    CHECK_THAT(s.notes[0], Catch::Contains("HubbleParam") && Catch::Contains("not applied"));
  }
  SECTION("GADGET-2 style: a cosmology in the Header without exponents is refused") {
    write_gadget_file(path);
    set_attr(path, "Header", "OmegaLambda", 0.7);
    set_attr(path, "Header", "HubbleParam", 0.7);
    CHECK_THAT(error_of([&] { io::read_snapshot(path); }), Catch::Contains("has no a_scaling/h_scaling"));
  }
}

TEST_CASE("snapshot errors are one line naming the file and the problem", "[io][snapshot]") {
  TempDir dir;
  auto check_message = [](const std::string& msg, const std::string& path, const std::string& problem) {
    INFO(msg);
    CHECK_THAT(msg, Catch::Contains("'" + path + "'") && Catch::Contains(problem));
    CHECK(msg.find('\n') == std::string::npos);
  };
  const std::string missing = dir / "missing.h5";
  check_message(error_of([&] { io::read_snapshot(missing); }), missing, "No such file");

  const std::string text = dir / "notes.txt";
  std::ofstream(text) << "not a snapshot\n";
  check_message(error_of([&] { io::read_snapshot(text); }), text, "not an HDF5 file");

  const std::string nan = dir / "nan.h5";
  io::Snapshot s = make_snapshot(2, 0, 3);
  s.particles.pos[3].y = std::numeric_limits<double>::quiet_NaN();
  io::write_snapshot(nan, s);
  check_message(error_of([&] { io::read_snapshot(nan); }), nan, "PartType4/Coordinates has a NaN");

  const std::string bad = dir / "lengths.h5";
  write_gadget_file(bad, 3);
  check_message(error_of([&] { io::read_snapshot(bad); }), bad, "inconsistent dataset lengths in PartType1");

  const std::string empty = dir / "empty.h5";
  hid_t f = H5Fcreate(empty.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Gclose(H5Gcreate2(f, "Header", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  H5Fclose(f);
  check_message(error_of([&] { io::read_snapshot(empty); }), empty, "no particles");
}

TEST_CASE("checkpoint round trip keeps the run's order and falls back to the previous one", "[io][snapshot]") {
  TempDir dir;
  // Particles deliberately not grouped by type: the restart must restore this order.
  io::Snapshot s = make_snapshot(4, 2, 5);
  std::swap(s.components[0], s.components[9]);
  std::swap(s.ids[0], s.ids[9]);
  // Module values of every kind, as the run's modules dump them.
  io::Checkpoint cp;
  cp.state = s;
  cp.integers["Step"] = 123456789012LL;
  cp.integers["SnapshotCount"] = 17;
  for (std::size_t i = 0; i < s.ids.size(); ++i) cp.per_particle["Levels"].push_back(static_cast<std::uint8_t>(i % 7));
  // Floats whose bits must survive (a subnormal, a value a uint8 would round away).
  for (std::size_t i = 0; i < s.ids.size(); ++i) cp.per_particle_floats["TreeOpenAcc"].push_back(1e-40f + 0.1f * i);
  cp.reals["Energy0"] = 1.0 / 3.0;
  cp.reals["ReferenceX"] = -2.0 / 7.0;
  cp.config_yaml = "Orbit:\n  r_p: 0.5\n  v_t: -19.6\n";

  io::write_checkpoint(dir.path.string(), cp);
  io::Checkpoint r = io::read_latest_checkpoint(dir.path.string());
  require_identical(cp.state, r.state);
  CHECK(r.integers == cp.integers);
  CHECK(r.per_particle == cp.per_particle);
  REQUIRE(r.per_particle_floats.size() == 1);
  CHECK(std::memcmp(r.floats("TreeOpenAcc").data(), cp.floats("TreeOpenAcc").data(), s.ids.size() * sizeof(float)) == 0);
  CHECK_THAT(error_of([&] { r.floats("Levels"); }), Catch::Contains("Levels"));
  CHECK(std::memcmp(&r.reals.at("Energy0"), &cp.reals.at("Energy0"), sizeof(double)) == 0);
  CHECK(r.reals == cp.reals);
  CHECK(r.integer("Step") == 123456789012LL);
  CHECK_THAT(error_of([&] { r.real("NoSuchValue"); }), Catch::Contains("NoSuchValue") && Catch::Contains("checkpoint.h5"));
  CHECK(r.config_yaml == cp.config_yaml);
  CHECK(r.note.empty());
  CHECK(!fs::exists(dir.path / "checkpoint.prev.h5"));

  // A second checkpoint keeps the first as checkpoint.prev.h5.
  io::Checkpoint later = cp;
  later.integers["Step"] += 100;
  later.state.particles.pos[2].x += 1.0;
  io::write_checkpoint(dir.path.string(), later);
  CHECK(fs::exists(dir.path / "checkpoint.prev.h5"));
  CHECK(!fs::exists(dir.path / "checkpoint.h5.tmp"));
  CHECK(io::read_latest_checkpoint(dir.path.string()).integer("Step") == later.integer("Step"));

  // Newest truncated (killed mid-copy, disk trouble): the previous one is used, with a note.
  const fs::path newest = dir.path / "checkpoint.h5";
  fs::resize_file(newest, fs::file_size(newest) / 2);
  r = io::read_latest_checkpoint(dir.path.string());
  CHECK(r.integer("Step") == cp.integer("Step"));
  require_identical(cp.state, r.state);
  CHECK_THAT(r.note, Catch::Contains("checkpoint.prev.h5") && Catch::Contains("checkpoint.h5'"));

  // Neither readable: one error naming both.
  fs::resize_file(dir.path / "checkpoint.prev.h5", 100);
  const std::string msg = error_of([&] { io::read_latest_checkpoint(dir.path.string()); });
  CHECK_THAT(msg, Catch::Contains("no readable checkpoint") && Catch::Contains("checkpoint.prev.h5"));
}

TEST_CASE("h5py finds the GADGET layout (check_snapshot_layout.py)", "[io][snapshot]") {
  const char* python = "/usr/bin/python3";
  if (::access(python, X_OK) != 0)
    FAIL("/usr/bin/python3 is missing: run tools/setup (it installs python3-h5py)");
  if (std::system("/usr/bin/python3 -c 'import h5py, numpy' >/dev/null 2>&1") != 0)
    FAIL("h5py is missing for /usr/bin/python3: run tools/setup (it installs python3-h5py)");

  // The script sits next to this source file, so no build-system help is needed.
  const fs::path script = fs::path(__FILE__).parent_path() / "check_snapshot_layout.py";
  REQUIRE(fs::exists(script));
  TempDir dir;
  const std::string path = dir / "snap.h5";
  io::write_snapshot(path, make_snapshot(6, 3, 8));
  const std::string cmd = std::string(python) + " '" + script.string() + "' '" + path + "'";
  const int rc = std::system(cmd.c_str());
  INFO(cmd);
  CHECK(rc == 0);

  // And the script does catch a broken layout.
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  REQUIRE(f >= 0);
  REQUIRE(H5Ldelete(f, "PartType4/Softening", H5P_DEFAULT) >= 0);
  H5Fclose(f);
  CHECK(std::system((cmd + " >/dev/null").c_str()) != 0);
}

namespace {

void delete_attr(const std::string& path, const char* object, const char* name) {
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  REQUIRE(f >= 0);
  hid_t o = H5Oopen(f, object, H5P_DEFAULT);
  REQUIRE(o >= 0);
  REQUIRE(H5Adelete(o, name) >= 0);
  H5Oclose(o);
  REQUIRE(H5Fclose(f) >= 0);
}

void require_one_line(const std::string& msg, const std::string& path) {
  INFO(msg);
  CHECK_THAT(msg, Catch::Contains("'" + path + "'"));
  CHECK(msg.find('\n') == std::string::npos);
}

}  // namespace

TEST_CASE("snapshot Parameters/G is in the file's own units (1e10 Msun: 43009.17)", "[io][snapshot]") {
  TempDir dir;
  const io::Snapshot s = make_snapshot(3, 4, 2);
  const std::string path = dir / "snap.h5";
  io::write_snapshot(path, s);
  io::Checkpoint cp;
  cp.state = s;
  io::write_checkpoint(dir.path.string(), cp);
  const std::string checkpoint = dir / "checkpoint.h5";
  // G in cgs, from this code's G in kpc (km/s)^2 / Msun.
  const double G_cgs = units::G * units::length_in_cm * units::velocity_in_cm_per_s * units::velocity_in_cm_per_s /
                       units::mass_in_g;
  for (const auto& [file, mass_unit] : {std::pair{path, 1e10}, std::pair{checkpoint, 1.0}}) {
    INFO(file);
    hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(f >= 0);
    const double G = attribute_number(f, "Parameters", "G");
    CHECK(G == Approx(units::G * mass_unit).epsilon(1e-15));  // 43009.17 in snapshots, 4.300917e-6 in checkpoints
    for (const char* group : {"Units", "Parameters"}) {
      INFO(group);
      // G in the units the file states, made cgs with them, is G.
      const double L = attribute_number(f, group, "UnitLength_in_cm"), M = attribute_number(f, group, "UnitMass_in_g"),
                   V = attribute_number(f, group, "UnitVelocity_in_cm_per_s");
      CHECK(G * L * V * V / M == Approx(G_cgs).epsilon(1e-15));
    }
    // The potential of a stored particle at a stored distance: G m / r in (km/s)^2 equals
    // the one from the mass in Msun, whatever unit the masses are stored in.
    hid_t d = H5Dopen2(f, "PartType4/Masses", H5P_DEFAULT);
    std::vector<double> m(2);
    REQUIRE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, m.data()) >= 0);
    H5Dclose(d);
    const double r_kpc = 0.37;
    CHECK(G * m[1] / r_kpc == Approx(units::G * s.particles.mass[8] / r_kpc).epsilon(1e-14));
    H5Fclose(f);
  }
  CHECK(io::read_snapshot(path).parameters == s.parameters);  // G is metadata, not a run parameter
}

TEST_CASE("a snapshot without unit attributes is refused unless --units declares them", "[io][snapshot]") {
  TempDir dir;
  const std::string path = dir / "no_units.hdf5";
  write_gadget_file(path, 4, false);

  SECTION("refused with one line naming the file and --units") {
    const std::string msg = error_of([&] { io::read_snapshot(path); });
    require_one_line(msg, path);
    CHECK_THAT(msg, Catch::Contains("no unit attributes") && Catch::Contains("--units gadget") &&
                        Catch::Contains("--units msun"));
  }
  SECTION("gadget: 1e10 Msun, kpc, km/s, time in kpc/(km/s)") {
    const io::Snapshot s = io::read_snapshot(path, io::SnapshotUnits::gadget);
    const io::Snapshot ref = [&] {
      const std::string with = dir / "with_units.hdf5";
      write_gadget_file(with);
      return io::read_snapshot(with);
    }();
    require_identical(ref, s);  // as the same file with GADGET's units stated
    CHECK(s.particles.mass[0] == Approx(2e5));                 // MassTable * 1e10 Msun
    CHECK(s.particles.mass[6] == Approx(3.0).epsilon(1e-6));  // Masses * 1e10 Msun
    CHECK(s.particles.pos[0].x == 1.5);
    CHECK(s.particles.vel[3].z == 13.0);
    CHECK(s.time == 0.5);
    REQUIRE(s.notes.size() == 3);  // and the two softening notes
    CHECK_THAT(s.notes[0], Catch::Contains("no unit attributes") && Catch::Contains("--units gadget"));
  }
  SECTION("msun: masses in Msun") {
    const io::Snapshot s = io::read_snapshot(path, io::SnapshotUnits::msun);
    CHECK(s.particles.mass[0] == 2e-5);
    CHECK(s.particles.mass[6] == static_cast<double>(3e-10f));
    CHECK(s.particles.pos[0].x == 1.5);
    CHECK(s.time == 0.5);
    CHECK_THAT(s.notes[0], Catch::Contains("--units msun"));
  }
  SECTION("some units stated: the others from --units, refused without it") {
    const double L = units::length_in_cm;
    set_attr(path, "Parameters", "UnitLength_in_cm", L);
    const std::string msg = error_of([&] { io::read_snapshot(path); });
    require_one_line(msg, path);
    CHECK_THAT(msg, Catch::Contains("no mass velocity unit") && Catch::Contains("--units"));
    const io::Snapshot s = io::read_snapshot(path, io::SnapshotUnits::gadget);
    CHECK(s.particles.mass[0] == Approx(2e5));
    CHECK_THAT(s.notes[0], Catch::Contains("no mass velocity unit") && Catch::Contains("--units gadget"));
  }
  SECTION("a file with no particle groups still says so") {
    const std::string empty = dir / "empty.h5";
    hid_t f = H5Fcreate(empty.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    H5Gclose(H5Gcreate2(f, "Header", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    H5Fclose(f);
    CHECK_THAT(error_of([&] { io::read_snapshot(empty); }), Catch::Contains("no particles"));
  }
}

TEST_CASE("snapshot --units for a file with its own units: refused when they disagree, else the file's", "[io][snapshot]") {
  TempDir dir;
  const io::Snapshot s = make_snapshot(3, 4, 2);
  const std::string path = dir / "snap.h5";
  io::write_snapshot(path, s);  // 1e10 Msun
  io::Checkpoint cp;
  cp.state = s;
  io::write_checkpoint(dir.path.string(), cp);  // Msun
  const std::string checkpoint = dir / "checkpoint.h5";

  require_identical(s, io::read_snapshot(path, io::SnapshotUnits::gadget), MassMatch::within_one_ulp);
  CHECK(io::read_snapshot(path, io::SnapshotUnits::gadget).notes.empty());
  require_identical(s, io::read_snapshot(checkpoint, io::SnapshotUnits::msun));
  for (const auto& [file, declared] :
       {std::pair{path, io::SnapshotUnits::msun}, std::pair{checkpoint, io::SnapshotUnits::gadget}}) {
    const std::string msg = error_of([&] { io::read_snapshot(file, declared); });
    require_one_line(msg, file);
    CHECK_THAT(msg, Catch::Contains("disagree with --units " + std::string(io::snapshot_units_name(declared))) &&
                        Catch::Contains("UnitMass_in_g") && Catch::Contains("leave --units out"));
  }
  // GADGET's classic cgs values (1.989e43 g, 3.085678e21 cm) are its units, not a clash.
  const std::string classic = dir / "classic.hdf5";
  write_gadget_file(classic, 4, false);
  set_attr(classic, "Parameters", "UnitLength_in_cm", 3.085678e21);
  set_attr(classic, "Parameters", "UnitMass_in_g", 1.989e43);
  set_attr(classic, "Parameters", "UnitVelocity_in_cm_per_s", 1e5);
  const io::Snapshot a = io::read_snapshot(classic), b = io::read_snapshot(classic, io::SnapshotUnits::gadget);
  require_identical(a, b);
  CHECK(b.particles.mass[0] == Approx(2e5 * 1.989e43 / (1e10 * units::mass_in_g)).epsilon(1e-15));  // the file's own
  // And a SWIFT-style file stating time, not velocity, is checked on the velocity it implies.
  delete_attr(classic, "Parameters", "UnitVelocity_in_cm_per_s");
  set_attr(classic, "Parameters", "UnitTime_in_s", 3.085678e21 / 1e6);  // 10 km/s
  CHECK_THAT(error_of([&] { io::read_snapshot(classic, io::SnapshotUnits::gadget); }),
             Catch::Contains("UnitVelocity_in_cm_per_s = 1000000"));
}
