// gcstream bench analyze: the time `gcstream analyze` takes on one snapshot, median of
// repeats, as a program that prints its figures (the analysis tests check results only).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "cli/bench_analyze.h"
#include "cli/json_output.h"
#include "util/median.h"

namespace gcstream::cli {

int run_bench_analyze(const BenchAnalyzeOptions& o) {
  if (!std::filesystem::is_regular_file(o.analysis.input))
    throw std::runtime_error("bench analyze: " + o.analysis.input + " is not a snapshot file");
  std::FILE* out = table_stream(o.common.json);
  // The analysis table of each repeat is not wanted here.
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> sink(std::fopen("/dev/null", "w"), &std::fclose);
  if (!sink) throw std::runtime_error("bench analyze: cannot open /dev/null");
  std::vector<double> times;
  AnalyzeOutput last;
  for (int r = 0; r < o.common.warmup + o.common.repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    last = run_analysis(o.analysis, sink.get());
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r >= o.common.warmup) times.push_back(t);
  }
  const auto& snap = last.report["snapshots"].at(0);
  const std::size_t n = snap["n_particles"].get<std::size_t>();
  const double t = median(times);
  std::fprintf(out, "%s: %zu particles (%zu of species %s, %zu in the stream), analysed in %.2f s (median of %d; %.3g particles/s)\n",
               o.analysis.input.c_str(), n, snap["n_species"].get<std::size_t>(), o.analysis.species.c_str(),
               snap["n_stream"].get<std::size_t>(), t, o.common.repeats, n / t);
  nlohmann::json records = nlohmann::json::array();
  records.push_back({{"benchmark", "analyze"},
                     {"input", o.analysis.input},
                     {"n", n},
                     {"n_species", snap["n_species"]},
                     {"n_stream", snap["n_stream"]},
                     {"species", o.analysis.species},
                     {"segment_deg", o.analysis.segment_deg},
                     {"status", snap["status"]},
                     {"seconds", t},
                     {"particles_per_second", n / t},
                     {"repeats", o.common.repeats},
                     {"warmup", o.common.warmup}});
  write_json(o.common.json, records);
  return 0;
}

}  // namespace gcstream::cli
