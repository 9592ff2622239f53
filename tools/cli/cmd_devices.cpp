// gcstream devices: the OpenCL platforms and devices this machine offers.
#include <cstdio>

#include "cl/device.h"
#include "cl/kernel_profile.h"
#include "cl/runtime.h"
#include "cli/commands.h"
#include "cli/json_output.h"
#include "gravity/direct_solver.h"
#include "gravity/tree_solver.h"

namespace gcstream::cli {
namespace {

struct DevicesOptions {
  std::string json;
  bool kernels = false;
};

// What each kernel family gets on a device: its kernel-table entry, and the direct and
// tree solvers as built there (their 1/sqrt and group sizes fitted to the compiled kernels).
nlohmann::json kernel_choices(const cl::DeviceInfo& d, std::FILE* out) {
  nlohmann::json k;
  const auto table = cl::kernel_profile(d);
  std::fprintf(out, "    kernel table entry %s (%s)\n", table.entry.c_str(), table.why.c_str());
  k["entry"] = table.entry;
  k["chosen_by"] = table.why;
  for (const auto& [family, choice] : table.describe()) {
    std::fprintf(out, "    %-11s %s\n", family.c_str(), choice.c_str());
    k[family] = choice;
  }
  try {
    auto rt = std::make_shared<cl::Runtime>(d);
    const std::string direct = DirectSolver(rt).config().describe();
    const std::string tree = TreeSolver(rt).config().describe();
    std::fprintf(out, "    %-11s %s\n    %-11s %s\n", "built", direct.c_str(), "", tree.c_str());
    k["direct_built"] = direct;
    k["tree_built"] = tree;
  } catch (const std::exception& e) {
    std::fprintf(out, "    %-11s %s\n", "not built", e.what());
    k["build_error"] = e.what();
  }
  return k;
}

nlohmann::json run_devices(const DevicesOptions& o) {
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
    if (o.kernels) records.back()["kernels"] = kernel_choices(d, out);
  }
  return records;
}

}  // namespace

Action add_devices_command(CLI::App& app) {
  const auto [sub, o] = add_subcommand<DevicesOptions>(app, "devices", "List OpenCL platforms and devices (the default is marked)");
  add_json_option(sub, o->json, "the list");
  sub->add_flag("--kernels", o->kernels,
                "Also show which variant and launch sizes each kernel uses on each device "
                "(GCSTREAM_KERNEL_PROFILE=gpu forces the GPU shapes)");
  return reporting(o, &DevicesOptions::json, run_devices);
}

}  // namespace gcstream::cli
