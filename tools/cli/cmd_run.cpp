// gcstream run: integrate a system and report its conservation.
// Until configs exist (simulation-driver issue) it runs the built-in demo: an
// isolated Plummer sphere with a fixed-step KDK leapfrog, printing the energy error.
#include <chrono>
#include <cmath>
#include <cstdio>

#include "analysis/energy.h"
#include "cl/runtime.h"
#include "cli/commands.h"
#include "cli/json_output.h"
#include "ic/plummer.h"
#include "sim/direct_solver.h"
#include "sim/fixed_step.h"
#include "units.h"

namespace gcstream::cli {
namespace {

struct RunOptions {
  std::string device, json;
  std::size_t n = 4096;
  double mass = 5e4;        // Msun
  double scale = 0.01;      // kpc
  double softening = 5e-4;  // kpc
  double crossing_times = 10;
  int steps_per_crossing = 256;
  int reports = 10;
  std::uint64_t seed = 1;
};

struct State {
  double time = 0, energy = 0, virial = 0;
};

State measure(cl::Runtime& rt, FixedStepIntegrator& integ, const DeviceParticles& dp, Particles& p, double t) {
  integ.compute_forces();
  dp.download(rt, p);
  const auto acc = integ.acc_pot().read(rt);
  std::vector<double> phi(acc.size());
  for (std::size_t i = 0; i < acc.size(); ++i) phi[i] = acc[i].s[3];
  const auto b = analysis::energy_budget(p, phi);
  return {t, b.total(), b.virial_ratio()};
}

int run_demo(const RunOptions& o) {
  auto rt = cl::Runtime::open(o.device);
  PlummerModel model{o.mass, o.scale, o.softening};
  Particles p = sample_plummer(model, o.n, units::G, o.seed);
  // Crossing time G M^(5/2) / (2|E|)^(3/2) of the model.
  const double t_cross = units::G * std::pow(o.mass, 2.5) / std::pow(2.0 * std::fabs(plummer_energy(model, units::G)), 1.5);
  const double dt = t_cross / o.steps_per_crossing;
  const long total_steps = std::lround(o.crossing_times * o.steps_per_crossing);

  DirectSolver solver(rt);
  DeviceParticles dp(*rt, p);
  FixedStepIntegrator integ(rt, solver, dp, units::G);
  std::FILE* out = table_stream(o.json);
  std::fprintf(out, "gcstream demo: isolated Plummer sphere, N = %zu, M = %g Msun, a = %g pc, eps = %g pc\n", o.n,
               o.mass, o.scale * 1e3, o.softening * 1e3);
  std::fprintf(out, "device: %s; direct kernel %s; dt = %.4g Myr (t_cross / %d)\n", rt->info().name.c_str(),
               solver.config().describe().c_str(), dt * units::time_unit_myr, o.steps_per_crossing);
  std::fprintf(out, "%12s %12s %16s %12s %10s\n", "t [Myr]", "t/t_cross", "E", "dE/E0", "2K/|W|");

  const State s0 = measure(*rt, integ, dp, p, 0.0);
  nlohmann::json rows = nlohmann::json::array();
  auto report = [&](const State& s) {
    const double rel = (s.energy - s0.energy) / std::fabs(s0.energy);
    std::fprintf(out, "%12.4f %12.3f %16.9g %12.3e %10.4f\n", s.time * units::time_unit_myr, s.time / t_cross,
                 s.energy, rel, s.virial);
    rows.push_back({{"time_myr", s.time * units::time_unit_myr}, {"energy", s.energy}, {"relative_energy_error", rel},
                    {"virial_ratio", s.virial}});
    return rel;
  };
  report(s0);
  const auto wall0 = std::chrono::steady_clock::now();
  long done = 0;
  double max_err = 0, last_err = 0;
  for (int r = 1; r <= o.reports; ++r) {
    const long target = total_steps * r / o.reports;
    integ.advance(target - done, dt);
    done = target;
    last_err = report(measure(*rt, integ, dp, p, done * dt));
    max_err = std::max(max_err, std::fabs(last_err));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::fprintf(out, "%ld steps in %.2f s (%.1f steps/s); final |dE/E| = %.3e, max %.3e\n", done, wall, done / wall,
               std::fabs(last_err), max_err);
  write_json(o.json, {{"model", "plummer"},
                      {"n", o.n},
                      {"steps", done},
                      {"dt_myr", dt * units::time_unit_myr},
                      {"crossing_time_myr", t_cross * units::time_unit_myr},
                      {"wall_seconds", wall},
                      {"steps_per_second", done / wall},
                      {"relative_energy_error", last_err},
                      {"max_relative_energy_error", max_err},
                      {"device", rt->info().name},
                      {"history", rows}});
  return 0;
}

}  // namespace

Action add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  auto* sub = app.add_subcommand("run", "Run a simulation (now: the built-in isolated Plummer demo)");
  sub->add_option("--device", o->device, "OpenCL device: index or name substring (default $GCSTREAM_DEVICE, GPU, PoCL)");
  sub->add_option("--json", o->json, "Also write the summary as JSON to FILE ('-' for stdout)");
  sub->add_option("--n", o->n, "Number of particles")->check(CLI::Range(std::size_t{1}, std::size_t{1} << 24));
  sub->add_option("--mass", o->mass, "Total mass [Msun]")->check(CLI::PositiveNumber);
  sub->add_option("--scale", o->scale, "Plummer radius [kpc]")->check(CLI::PositiveNumber);
  sub->add_option("--softening", o->softening, "Plummer softening length [kpc]")->check(CLI::NonNegativeNumber);
  sub->add_option("--crossing-times", o->crossing_times, "Duration in crossing times")->check(CLI::PositiveNumber);
  sub->add_option("--steps-per-crossing", o->steps_per_crossing, "Time steps per crossing time")
      ->check(CLI::PositiveNumber);
  sub->add_option("--reports", o->reports, "Energy reports during the run")->check(CLI::PositiveNumber);
  sub->add_option("--seed", o->seed, "Random seed of the initial conditions");
  return [o] { return run_demo(*o); };
}

}  // namespace gcstream::cli
