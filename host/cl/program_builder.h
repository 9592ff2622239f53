#pragma once
#include <string>
#include <vector>

#include "cl/device.h"
#include "cl/opencl.h"

namespace gcstream::cl {

// Builds a program from embedded kernel files for one device. The files are joined in
// order with #line markers, so the compiler's messages name the right file and line.
// Binaries are cached on disk under $GCSTREAM_CACHE_DIR (default
// $XDG_CACHE_HOME/gcstream or ~/.cache/gcstream; "off" disables), keyed by device,
// driver, options and source. A failed build throws a one-line error naming the kernel
// file and the first compiler error; the whole build log is saved to a file it names.
::cl::Program build_program(const ::cl::Context& context, const DeviceInfo& device,
                            const std::vector<std::string>& files, const std::string& options);

// The same, from source texts given directly: (file name, text) pairs.
::cl::Program build_program_from_sources(const ::cl::Context& context, const DeviceInfo& device,
                                         const std::vector<std::pair<std::string, std::string>>& sources,
                                         const std::string& options);

}  // namespace gcstream::cl
