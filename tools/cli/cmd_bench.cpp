// gcstream bench <name>: benchmark programs that print their figures (and JSON).
#include "cli/bench_analyze.h"
#include "cli/bench_direct.h"
#include "cli/bench_host_field.h"
#include "cli/bench_sample.h"
#include "cli/bench_tree.h"
#include "cli/commands.h"

namespace gcstream::cli {
namespace {

// --json, --repeats and (where the benchmark has untimed runs) --warmup.
void add_timing(CLI::App* sub, BenchCommon& c, bool warmup = true) {
  sub->add_option("--json", c.json, "Also write the results as JSON to FILE ('-' for stdout)");
  sub->add_option("--repeats", c.repeats, "Timed runs per case (the median is reported)")->check(CLI::PositiveNumber);
  if (warmup) sub->add_option("--warmup", c.warmup, "Untimed runs before timing")->check(CLI::NonNegativeNumber);
}

// The device benchmarks' options: the timing ones and --device.
void add_common(CLI::App* sub, BenchCommon& c) {
  sub->add_option("--device", c.device, "OpenCL device: index or name substring (default $GCSTREAM_DEVICE, GPU, PoCL)");
  add_timing(sub, c);
}

}  // namespace

Action add_bench_command(CLI::App& app) {
  auto* bench = app.add_subcommand("bench", "Benchmarks: throughput on the chosen device");
  bench->require_subcommand(1);

  auto direct = std::make_shared<BenchDirectOptions>();
  auto* d = bench->add_subcommand("direct", "Direct-summation forces: interactions/s vs a single-threaded C++ loop");
  add_common(d, direct->common);
  d->add_option("--sizes", direct->sizes, "Particle numbers N (comma-separated)")->delimiter(',')->check(CLI::PositiveNumber);
  d->add_option("--cpu-targets", direct->cpu_targets, "Targets timed in the C++ loop (0 skips it)");
  d->add_option("--variant", direct->variant, "Kernel: auto, vector (CPU) or tiled (GPU)")
      ->check(CLI::IsMember({"auto", "vector", "tiled"}));
  d->add_option("--vector-width", direct->vector_width, "Vector kernel: targets per work item (4, 8, 16)");
  d->add_option("--work-group-size", direct->work_group_size, "Tiled kernel: work-group size");
  d->add_option("--rsqrt", direct->rsqrt, "Reciprocal square root: auto, rsqrt, native_rsqrt, newton or x86")
      ->check(CLI::IsMember({"auto", "rsqrt", "native_rsqrt", "newton", "x86"}));

  auto field = std::make_shared<BenchHostFieldOptions>();
  auto* h = bench->add_subcommand("host-field", "Host-galaxy field: evaluations/s on the device");
  add_common(h, field->common);
  h->add_option("--sizes", field->sizes, "Particle numbers N (comma-separated)")->delimiter(',')->check(CLI::PositiveNumber);
  h->add_option("--model", field->model, "GalPot parameter file (default: built-in DB98 model 1)")->check(CLI::ExistingFile);

  auto sample = std::make_shared<BenchSampleOptions>();
  auto* s = bench->add_subcommand("sample", "Initial conditions: seconds to sample a Dehnen subhalo (default LCo)");
  add_timing(s, sample->common, false);
  s->add_option("--mass", sample->mass, "M0 [Msun]");
  s->add_option("--r0", sample->r0, "r0 [kpc]");
  s->add_option("--gamma", sample->gamma, "inner slope gamma");
  s->add_option("--particle-mass", sample->particle_mass, "particle mass [Msun]");

  auto tree = std::make_shared<BenchTreeOptions>();
  auto* t = bench->add_subcommand("tree", "Tree and FMM forces on the standard GC-in-subhalo bodies, side by side: time and error per theta");
  add_common(t, tree->common);
  t->add_option("--sizes", tree->sizes, "Subhalo masses M0 [Msun] of the bodies (1e8: 1.43e5 particles, 1e9: 1.34e6)")
      ->delimiter(',')->check(CLI::PositiveNumber);
  t->add_option("--gamma", tree->gamma, "Inner slope of the subhalos' Dehnen profile (1: the standard cusp, 0: a core as SCo's)")
      ->check(CLI::Range(0.0, 2.0));
  t->add_option("--solvers", tree->solvers, "Solvers to compare (comma-separated: tree, fmm)")->delimiter(',');
  t->add_option("--thetas", tree->thetas, "Tree opening angles (comma-separated)")->delimiter(',')->check(CLI::Range(0.0, 1.0));
  t->add_option("--fmm-thetas", tree->fmm_thetas, "FMM opening angles (comma-separated, > 0; default 0.7,0.8,0.9,1.0, 1.0 being Gravity:fmm_theta's default)")
      ->delimiter(',')->check(CLI::Range(1e-3, 1.0));
  t->add_option("--fmm-target-thetas", tree->fmm_target_thetas,
                "FMM target-side limits b_T/d of the local expansions (comma-separated, (0, 1]; default: the solver's)")
      ->delimiter(',')->check(CLI::Range(1e-3, 1.0));
  t->add_option("--fmm-order", tree->fmm_order, "FMM expansion order, 2..6 (default: the solver's)");
  t->add_option("--fmm-source-order", tree->fmm_source_order,
                "FMM source multipoles: 2 (quadrupole) or 3 (octupole; default: the solver's)");
  t->add_option("--sample", tree->sample, "Particles checked against the double-precision direct sum")
      ->check(CLI::PositiveNumber);
  t->add_option("--leaf-size", tree->leaf_size, "Particles per leaf (default: the solver's)");
  t->add_option("--group-vectors", tree->group_vectors, "Target vectors sharing one walk (default: the solver's)");
  t->add_option("--vector-width", tree->vector_width, "SIMD lanes per target vector: 4, 8 or 16 (default: the device's)");
  t->add_flag("--bmax-opening", tree->bmax_opening, "Opening radius from the cells' particle extent (faster, less robust)");
  t->add_option("--alphas", tree->alphas,
                "Also the tree with the relative opening criterion at these tolerances, theta its guard (comma-separated)")
      ->delimiter(',')->check(CLI::PositiveNumber);
  t->add_option("--soft-open", tree->soft_open, "Open cells within this many pair softenings (default: the solver's)");

  auto analyze = std::make_shared<BenchAnalyzeOptions>();
  auto* a = bench->add_subcommand("analyze", "Stream analysis: seconds for gcstream analyze on one snapshot, same options");
  a->add_option("snapshot", analyze->analysis.input, "Snapshot file (.hdf5)")->required();
  add_analyze_options(a, analyze->analysis);
  add_timing(a, analyze->common);  // analyze's own --device picks clblast's (add_analyze_options)

  return [d, direct, h, field, s, sample, t, tree, a, analyze] {
    if (a->parsed()) return run_bench_analyze(*analyze);
    if (t->parsed()) return run_bench_tree(*tree);
    if (d->parsed()) return run_bench_direct(*direct);
    if (h->parsed()) return run_bench_host_field(*field);
    if (s->parsed()) return run_bench_sample(*sample);
    return 2;
  };
}

}  // namespace gcstream::cli
