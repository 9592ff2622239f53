// gcstream bench sample: time to set up a Dehnen subhalo from its Eddington DF.
#include <chrono>
#include <cstdio>

#include "cli/bench_sample.h"
#include "cli/json_output.h"
#include "ic/dehnen_sphere.h"
#include "util/median.h"

namespace gcstream::cli {

int run_bench_sample(const BenchSampleOptions& o) {
  ic::DehnenSphereParams p;
  p.mass = o.mass;
  p.r0 = o.r0;
  p.gamma = o.gamma;
  p.particle_mass = o.particle_mass;
  std::FILE* out = table_stream(o.common.json);
  nlohmann::json records = nlohmann::json::array();
  std::vector<double> times;
  std::size_t n = 0;
  for (int r = 0; r < o.common.repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto s = ic::sample_dehnen_sphere(p, 1 + r);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    n = s.particles.size();
  }
  const double t = median(times);
  std::fprintf(out, "Dehnen M0 = %g Msun, r0 = %g kpc, gamma = %g: %zu particles of %g Msun sampled in %.2f s (%.3g /s), "
               "DF included\n", o.mass, o.r0, o.gamma, n, o.particle_mass, t, n / t);
  records.push_back({{"benchmark", "sample"}, {"n", n}, {"seconds", t}, {"particles_per_second", n / t},
                     {"mass", o.mass}, {"r0", o.r0}, {"gamma", o.gamma}});
  write_json(o.common.json, records);
  return 0;
}

}  // namespace gcstream::cli
