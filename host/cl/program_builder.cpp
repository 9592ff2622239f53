#include "cl/program_builder.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cl/binary_cache.h"
#include "cl/embedded_kernels.h"
#include "cl/error.h"

namespace gcstream::cl {
namespace {

std::string joined_source(const std::vector<std::pair<std::string, std::string>>& sources) {
  std::string text;
  for (const auto& [name, body] : sources) text += "#line 1 \"" + name + "\"\n" + body + "\n";
  return text;
}

std::string main_file(const std::vector<std::pair<std::string, std::string>>& sources) {
  return sources.empty() ? std::string("<none>") : sources.back().first;
}

// The first line of a build log that reports an error, to put in a one-line message.
std::string first_error_line(const std::string& log) {
  std::istringstream in(log);
  std::string line, first_nonempty;
  while (std::getline(in, line)) {
    if (first_nonempty.empty() && !line.empty()) first_nonempty = line;
    if (line.find("error") != std::string::npos) return line;
  }
  return first_nonempty.empty() ? "(empty build log)" : first_nonempty;
}

std::string save_log(const BinaryCache& cache, const std::string& key, const std::string& log) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path dir = cache.enabled() ? fs::path(cache.directory()) : fs::temp_directory_path(ec);
  fs::create_directories(dir, ec);
  const fs::path file = dir / ("build-" + key + ".log");
  std::ofstream out(file);
  out << log;
  return out ? file.string() : std::string();
}

std::string build_log(const ::cl::Program& program, const ::cl::Device& device) {
  try {
    return program.getBuildInfo<CL_PROGRAM_BUILD_LOG>(device);
  } catch (const ::cl::Error&) {
    return {};
  }
}

std::vector<unsigned char> program_binary(const ::cl::Program& program) {
  try {
    auto binaries = program.getInfo<CL_PROGRAM_BINARIES>();
    return binaries.empty() ? std::vector<unsigned char>() : binaries.front();
  } catch (const ::cl::Error&) {
    return {};
  }
}

// Tries the cached binary; a stale or rejected binary is simply rebuilt from source.
bool try_cached(const ::cl::Context& context, const DeviceInfo& device, const BinaryCache& cache,
                const std::string& key, const std::string& options, ::cl::Program& out) {
  auto binary = cache.load(key);
  if (!binary) return false;
  try {
    ::cl::Program p(context, {device.device}, ::cl::Program::Binaries{*binary});
    p.build({device.device}, options.c_str());
    out = p;
    return true;
  } catch (const ::cl::Error&) {
    return false;
  }
}

}  // namespace

::cl::Program build_program_from_sources(const ::cl::Context& context, const DeviceInfo& device,
                                         const std::vector<std::pair<std::string, std::string>>& sources,
                                         const std::string& requested_options) {
  // Argument names and types are kept (clGetKernelArgInfo), for tests and diagnostics
  // that check kernels by their declared signatures (tests/support/ftz_driver.h). Intel's
  // CPU runtime drops them from a program loaded from a binary: such checks run with
  // GCSTREAM_CACHE_DIR=off.
  const std::string options = requested_options + " -cl-kernel-arg-info";
  const std::string text = joined_source(sources);
  const BinaryCache cache;
  const std::string key = BinaryCache::digest(device.platform + "\n" + device.name + "\n" + device.driver_version +
                                              "\n" + device.version + "\n" + options + "\n" + text);
  ::cl::Program program;
  if (try_cached(context, device, cache, key, options, program)) return program;

  program = checked("creating the program for " + main_file(sources), [&] { return ::cl::Program(context, text); });
  try {
    program.build({device.device}, options.c_str());
  } catch (const ::cl::Error& e) {
    if (e.err() != CL_BUILD_PROGRAM_FAILURE) rethrow(e, "building " + main_file(sources));
    const std::string log = build_log(program, device.device);
    const std::string saved = save_log(cache, key, log);
    throw Error(e.err(), "OpenCL build of " + main_file(sources) + " failed on " + device.name + ": " +
                             first_error_line(log) + (saved.empty() ? "" : " (full build log: " + saved + ")"));
  }
  cache.store(key, program_binary(program));
  return program;
}

::cl::Program build_program(const ::cl::Context& context, const DeviceInfo& device,
                            const std::vector<std::string>& files, const std::string& options) {
  std::vector<std::pair<std::string, std::string>> sources;
  for (const auto& f : files) sources.emplace_back(f, embedded_kernel_source(f));
  return build_program_from_sources(context, device, sources, options);
}

}  // namespace gcstream::cl
