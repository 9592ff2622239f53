#include <catch2/catch.hpp>

#include <hdf5.h>

#include <cstdio>

#include "analysis/stream_analysis.h"
#include "analysis/time_series.h"
#include "io/run_directory.h"
#include "synthetic_stream.h"

using namespace gcstream;
using namespace gcstream::analysis;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

void require_one_line(const std::string& message, const std::string& needle) {
  INFO(message);
  CHECK_THAT(message, Catch::Contains(needle));
  CHECK(message.find('\n') == std::string::npos);
}

}  // namespace

TEST_CASE("bad input gives one clear line each", "[analysis]") {
  const auto o = test::default_analysis();
  require_one_line(error_of([&] { analyze_snapshot(io::Snapshot{}, o, cpu_linalg()); }), "no particles");

  io::Snapshot dm_only;
  test::add_plummer(dm_only, {60, 0, 0}, {0, 200, 0}, 1e7, 0.3, 500, io::Component::dark_matter, 1);
  require_one_line(error_of([&] { analyze_snapshot(dm_only, o, cpu_linalg()); }), "no globular-cluster stars");

  test::ArcSpec few;
  few.n = 12;
  require_one_line(error_of([&] { analyze_snapshot(test::make_arc_stream(few), o, cpu_linalg()); }),
                   "too few stars for a track");

  require_one_line(error_of([] { io::read_snapshot("/nonexistent/snapshot_000.hdf5"); }), "snapshot_000.hdf5");
  require_one_line(error_of([] { io::RunDirectory("/nonexistent-run").snapshots(); }), "not a run directory");

  // A snapshot from another code: gas (PartType0) only.
  const std::string gas = "/tmp/gcstream-test-analysis-gas.hdf5";
  io::Snapshot foreign;
  for (int i = 0; i < 100; ++i) test::add_particle(foreign, {double(i), 0, 0}, {0, 0, 0}, 1, io::Component{0});
  io::write_snapshot(gas, foreign);
  require_one_line(error_of([&] { analyze_snapshot(io::read_snapshot(gas), o, cpu_linalg()); }), "not a gcstream");
  std::remove(gas.c_str());

  // An HDF5 file without the GADGET groups at all.
  const std::string bare = "/tmp/gcstream-test-analysis-bare.hdf5";
  const hid_t f = H5Fcreate(bare.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Gclose(H5Gcreate2(f, "Data", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  H5Fclose(f);
  const std::string message = error_of([&] { analyze_snapshot(io::read_snapshot(bare), o, cpu_linalg()); });
  CHECK_FALSE(message.empty());
  CHECK(message.find('\n') == std::string::npos);
  std::remove(bare.c_str());
}
