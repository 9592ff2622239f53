// gcstream bench host-field: host-galaxy field evaluations per second on the device.
#include <cmath>
#include <cstdio>

#include "cl/runtime.h"
#include "cli/bench_host_field.h"
#include "cli/json_output.h"
#include "potential/device_table.h"
#include "potential/factory.h"
#include "external/host_field.h"
#include "util/median.h"
#include "util/rng.h"

namespace gcstream::cli {

int run_bench_host_field(const BenchHostFieldOptions& o) {
  auto rt = cl::Runtime::open(o.common.device);
  const auto spec = potential::HostGalaxySpec::from_model_option(o.model);
  DeviceHostField field(rt, potential::FieldTable::from_potential(*potential::make_host_galaxy(spec)));
  std::FILE* out = table_stream(o.common.json);
  std::fprintf(out, "device: %s (%s)\nmodel: %s\n%10s %14s %22s\n", rt->info().name.c_str(), rt->info().platform.c_str(),
               spec.label().c_str(), "N", "kernel [ms]", "evaluations/s");
  nlohmann::json records = nlohmann::json::array();
  for (std::size_t n : o.sizes) {
    // Particles spread as in a run: log-uniform in radius from 0.1 to 200 kpc, isotropic.
    Particles p;
    p.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      Rng rng(9, i);
      const double r = 0.1 * std::pow(2000.0, rng.uniform()), cz = 2 * rng.uniform() - 1;
      const double sz = std::sqrt(1 - cz * cz), ph = 2 * M_PI * rng.uniform();
      p.pos[i] = {r * sz * std::cos(ph), r * sz * std::sin(ph), r * cz};
      p.mass[i] = 1;
      p.softening[i] = 0.01;
    }
    DeviceParticles dp(*rt, p);
    const ActiveSet all = ActiveSet::everyone(*rt, n);
    cl::DeviceArray<cl_double4> ext(*rt, n, "host-field accelerations");
    std::vector<double> times;
    for (int r = 0; r < o.common.warmup + o.common.repeats; ++r) {
      field.evaluate(dp, all, ext);
      const double t = field.last_kernel_seconds();
      if (r >= o.common.warmup) times.push_back(t);
    }
    const double t = median(times);
    std::fprintf(out, "%10zu %14.3f %22.4g\n", n, t * 1e3, n / t);
    records.push_back({{"benchmark", "host-field"},
                       {"n", n},
                       {"evaluations_per_second", n / t},
                       {"kernel_seconds_median", t},
                       {"kernel_seconds", times},
                       {"device", rt->info().name},
                       {"model", spec.label()}});
  }
  write_json(o.common.json, records);
  return 0;
}

}  // namespace gcstream::cli
