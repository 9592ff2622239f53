#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "cl/opencl.h"

namespace gcstream::cl {

// What the engine needs to know about a device to pick kernels and report it.
struct DeviceInfo {
  std::size_t index = 0;  // position in list_devices(), what --device N means
  std::string platform;
  std::string name;
  std::string vendor;
  std::string version;         // CL_DEVICE_VERSION
  std::string driver_version;  // CL_DRIVER_VERSION
  bool is_cpu = false;
  bool is_gpu = false;
  bool fp64 = false;
  unsigned compute_units = 0;
  unsigned preferred_float_width = 1;
  unsigned native_float_width = 1;  // CL_DEVICE_NATIVE_VECTOR_WIDTH_FLOAT: 16 with AVX-512, 8 with AVX2
  std::size_t max_work_group_size = 1;
  unsigned long long global_memory = 0;
  unsigned long long local_memory = 0;
  unsigned long long max_allocation = 0;
  ::cl::Device device;
};

// Every device of every platform, in a stable order (platform, then device).
// Throws a one-line error when no OpenCL platform is installed.
std::vector<DeviceInfo> list_devices();

// Picks a device: `spec` is an index into list_devices() or a case-insensitive
// substring of a platform name (the first such platform's first device), else of
// "platform device" names; empty means $GCSTREAM_DEVICE, and if that is
// unset, the first GPU, else a PoCL CPU device, else the first device.
DeviceInfo select_device(const std::string& spec);

}  // namespace gcstream::cl
