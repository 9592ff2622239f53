#include "cl/device.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <stdexcept>

#include "cl/error.h"

namespace gcstream::cl {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\0' || std::isspace(static_cast<unsigned char>(s.back()))))
    s.pop_back();
  return s;
}

DeviceInfo describe(const ::cl::Platform& platform, const ::cl::Device& d, std::size_t index) {
  DeviceInfo info;
  info.index = index;
  info.platform = trimmed(platform.getInfo<CL_PLATFORM_NAME>());
  info.name = trimmed(d.getInfo<CL_DEVICE_NAME>());
  info.vendor = trimmed(d.getInfo<CL_DEVICE_VENDOR>());
  info.version = trimmed(d.getInfo<CL_DEVICE_VERSION>());
  info.driver_version = trimmed(d.getInfo<CL_DRIVER_VERSION>());
  const auto type = d.getInfo<CL_DEVICE_TYPE>();
  info.is_cpu = (type & CL_DEVICE_TYPE_CPU) != 0;
  info.is_gpu = (type & CL_DEVICE_TYPE_GPU) != 0;
  info.fp64 = d.getInfo<CL_DEVICE_EXTENSIONS>().find("cl_khr_fp64") != std::string::npos;
  info.compute_units = d.getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>();
  info.preferred_float_width = d.getInfo<CL_DEVICE_PREFERRED_VECTOR_WIDTH_FLOAT>();
  info.native_float_width = d.getInfo<CL_DEVICE_NATIVE_VECTOR_WIDTH_FLOAT>();
  info.max_work_group_size = d.getInfo<CL_DEVICE_MAX_WORK_GROUP_SIZE>();
  info.global_memory = d.getInfo<CL_DEVICE_GLOBAL_MEM_SIZE>();
  info.local_memory = d.getInfo<CL_DEVICE_LOCAL_MEM_SIZE>();
  info.max_allocation = d.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>();
  info.device = d;
  return info;
}

bool is_index(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

std::string available(const std::vector<DeviceInfo>& devices) {
  std::string s;
  for (const auto& d : devices)
    s += (s.empty() ? "" : ", ") + std::to_string(d.index) + ": " + d.name;
  return s;
}

}  // namespace

std::vector<DeviceInfo> list_devices() {
  std::vector<::cl::Platform> platforms;
  try {
    ::cl::Platform::get(&platforms);
  } catch (const ::cl::Error& e) {
    if (e.err() != -1001) rethrow(e, "listing OpenCL platforms");  // -1001: the ICD loader found none
    platforms.clear();
  }
  if (platforms.empty())
    throw Error(-1001,
                "no OpenCL platform found: install an ICD such as pocl-opencl-icd (tools/setup does) "
                "or check OCL_ICD_VENDORS");
  std::vector<DeviceInfo> devices;
  for (const auto& p : platforms) {
    std::vector<::cl::Device> ds;
    try {
      p.getDevices(CL_DEVICE_TYPE_ALL, &ds);
    } catch (const ::cl::Error& e) {
      if (e.err() == CL_DEVICE_NOT_FOUND) continue;  // an empty platform is not an error
      rethrow(e, "listing the devices of a platform");
    }
    for (const auto& d : ds) devices.push_back(describe(p, d, devices.size()));
  }
  if (devices.empty()) throw Error(CL_DEVICE_NOT_FOUND, "no OpenCL device found on any platform");
  return devices;
}

DeviceInfo select_device(const std::string& spec_in) {
  std::string spec = spec_in;
  std::string source = "--device";
  if (spec.empty()) {
    if (const char* env = std::getenv("GCSTREAM_DEVICE"); env && *env) {
      spec = env;
      source = "GCSTREAM_DEVICE";
    }
  }
  const auto devices = list_devices();
  if (spec.empty()) {
    for (const auto& d : devices)
      if (d.is_gpu) return d;
    for (const auto& d : devices)
      if (d.is_cpu && lower(d.platform).find("portable computing language") != std::string::npos) return d;
    return devices.front();
  }
  if (is_index(spec)) {
    const auto i = std::stoull(spec);
    if (i < devices.size()) return devices[i];
    throw std::runtime_error("unknown device '" + spec + "' (" + source + "): there are " +
                             std::to_string(devices.size()) + " devices (" + available(devices) + ")");
  }
  // Platform names first: "Intel" is Intel's runtime, not PoCL's device named after an Intel CPU.
  const std::string needle = lower(spec);
  for (const auto& d : devices)
    if (lower(d.platform).find(needle) != std::string::npos) return d;
  for (const auto& d : devices)
    if (lower(d.platform + " " + d.name).find(needle) != std::string::npos) return d;
  throw std::runtime_error("unknown device '" + spec + "' (" + source + "): no device name contains it (" +
                           available(devices) + ")");
}

}  // namespace gcstream::cl
