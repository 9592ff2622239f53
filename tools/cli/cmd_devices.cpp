// gcstream devices: the OpenCL platforms and devices this machine offers.
#include <cstdio>

#include "cl/device.h"
#include "cli/commands.h"
#include "cli/json_output.h"

namespace gcstream::cli {
namespace {

struct DevicesOptions {
  std::string json;
};

int run_devices(const DevicesOptions& o) {
  const auto devices = cl::list_devices();
  const auto chosen = cl::select_device("");
  std::FILE* out = table_stream(o.json);
  nlohmann::json records = nlohmann::json::array();
  std::fprintf(out, "%-3s %-28s %-44s %-5s %4s %9s %5s\n", "#", "platform", "device", "type", "CUs", "memory", "fp64");
  for (const auto& d : devices) {
    const char* type = d.is_gpu ? "GPU" : d.is_cpu ? "CPU" : "other";
    std::fprintf(out, "%-3zu %-28.28s %-44.44s %-5s %4u %6.1f GiB %5s%s\n", d.index, d.platform.c_str(),
                 d.name.c_str(), type, d.compute_units, d.global_memory / 1073741824.0, d.fp64 ? "yes" : "no",
                 d.index == chosen.index ? "  <- default" : "");
    records.push_back({{"index", d.index},
                       {"platform", d.platform},
                       {"name", d.name},
                       {"vendor", d.vendor},
                       {"type", type},
                       {"version", d.version},
                       {"driver_version", d.driver_version},
                       {"compute_units", d.compute_units},
                       {"global_memory_bytes", d.global_memory},
                       {"local_memory_bytes", d.local_memory},
                       {"max_work_group_size", d.max_work_group_size},
                       {"preferred_float_vector_width", d.preferred_float_width},
                       {"fp64", d.fp64},
                       {"default", d.index == chosen.index}});
  }
  write_json(o.json, records);
  return 0;
}

}  // namespace

Action add_devices_command(CLI::App& app) {
  auto opts = std::make_shared<DevicesOptions>();
  auto* sub = app.add_subcommand("devices", "List OpenCL platforms and devices (the default is marked)");
  sub->add_option("--json", opts->json, "Also write the list as JSON to FILE ('-' for stdout)");
  return [opts] { return run_devices(*opts); };
}

}  // namespace gcstream::cli
