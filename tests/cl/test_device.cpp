// Device discovery and selection.
#include <catch2/catch.hpp>
#include <cstdlib>

#include "cl/device.h"
#include "cl/error.h"
#include "support/scoped_env.h"

using namespace gcstream;
namespace gcl = gcstream::cl;


TEST_CASE("devices are listed with their properties", "[cl][device]") {
  const auto devices = gcl::list_devices();
  REQUIRE(!devices.empty());
  for (std::size_t i = 0; i < devices.size(); ++i) {
    CHECK(devices[i].index == i);
    CHECK(!devices[i].name.empty());
    CHECK(devices[i].compute_units > 0);
  }
}

TEST_CASE("a device is picked by index, name substring or GCSTREAM_DEVICE", "[cl][device]") {
  test::ScopedEnv no_device_choice("GCSTREAM_DEVICE", nullptr);
  const auto devices = gcl::list_devices();
  CHECK(gcl::select_device("0").index == 0);
  const auto& first = devices.front();
  CHECK(gcl::select_device(first.name.substr(0, 5)).name.substr(0, 5) == first.name.substr(0, 5));
  setenv("GCSTREAM_DEVICE", "0", 1);
  CHECK(gcl::select_device("").index == 0);
}

TEST_CASE("a platform name picks that platform, before device names are searched", "[cl][device]") {
  // PoCL names its CPU device after the processor ("...-Intel(R) Xeon(R)..."): the spec
  // "Intel" must still mean Intel's runtime where that is installed.
  test::ScopedEnv no_device_choice("GCSTREAM_DEVICE", nullptr);
  for (const auto& d : gcl::list_devices()) {
    CHECK(gcl::select_device(d.platform).platform == d.platform);
    const std::string first_word = d.platform.substr(0, d.platform.find(' '));
    CHECK(gcl::select_device(first_word).platform.find(first_word) != std::string::npos);
  }
}

TEST_CASE("an unknown device is a clear error", "[cl][device]") {
  test::ScopedEnv no_device_choice("GCSTREAM_DEVICE", nullptr);
  CHECK_THROWS_WITH(gcl::select_device("no-such-device-xyz"), Catch::Contains("unknown device 'no-such-device-xyz'"));
  CHECK_THROWS_WITH(gcl::select_device("999"), Catch::Contains("unknown device '999'"));
  setenv("GCSTREAM_DEVICE", "bogus-gpu", 1);
  CHECK_THROWS_WITH(gcl::select_device(""), Catch::Contains("GCSTREAM_DEVICE"));
}

TEST_CASE("OpenCL error codes have their names", "[cl][error]") {
  CHECK(std::string(gcl::error_name(CL_OUT_OF_RESOURCES)) == "CL_OUT_OF_RESOURCES");
  CHECK(std::string(gcl::error_name(CL_INVALID_KERNEL_ARGS)) == "CL_INVALID_KERNEL_ARGS");
  CHECK(std::string(gcl::error_name(-1001)) == "CL_PLATFORM_NOT_FOUND_KHR");
  try {
    gcl::checked("doing a test", [] { throw ::cl::Error(CL_INVALID_VALUE, "clTestCall"); });
    FAIL("no exception");
  } catch (const gcl::Error& e) {
    CHECK(std::string(e.what()) == "OpenCL error CL_INVALID_VALUE (-30) in clTestCall while doing a test");
  }
}
