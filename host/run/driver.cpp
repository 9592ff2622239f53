#include "run/driver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "cl/runtime.h"
#include "config/restart_settings.h"
#include "config/run_config.h"
#include "external/host_field.h"
#include "gravity/force_solver_choice.h"
#include "integrate/block_step.h"
#include "io/checkpoint.h"
#include "io/directory_lock.h"
#include "io/run_directory.h"
#include "potential/device_table.h"
#include "potential/factory.h"
#include "run/checkpoint_policy.h"
#include "run/diagnostics.h"
#include "run/force_reference.h"
#include "run/outputs.h"
#include "run/progress.h"
#include "run/run_clock.h"
#include "run/run_status.h"
#include "run/scenario.h"
#include "run/stop_signal.h"
#include "units.h"

namespace gcstream::run {
namespace {

using Clock = std::chrono::steady_clock;

// Refuses, before sampling anything, a configuration whose particles cannot fit on the
// device (state, forces, field and solver buffers: about 256 bytes per particle).
void check_fits(const config::RunConfig& cfg, const cl::DeviceInfo& device) {
  if (!cfg.string("InitialConditions", "file").empty()) return;
  double n = 0;
  if (cfg.has_subhalo())
    n += cfg.real("Subhalo", "mass_fraction") * cfg.real("Subhalo", "mass") / cfg.real("Subhalo", "particle_mass");
  if (cfg.has_subhalo() && cfg.boolean("StellarHalo", "enabled"))
    n += cfg.real("StellarHalo", "mass") / cfg.real("StellarHalo", "particle_mass");
  if (cfg.boolean("Cluster", "enabled")) n += cfg.real("Cluster", "mass") / cfg.real("Cluster", "particle_mass");
  const double bytes = 256.0 * n;
  if (bytes > 0.9 * static_cast<double>(device.global_memory) || n > 2.6e8) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "the configuration asks for %.3g particles (about %.1f GiB of device memory), more "
                  "than %s holds (%.1f GiB); use heavier particles",
                  n, bytes / 1073741824.0, device.name.c_str(), device.global_memory / 1073741824.0);
    throw std::runtime_error(buf);
  }
}

bool finite_state(const Particles& p) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!std::isfinite(p.pos[i].x + p.pos[i].y + p.pos[i].z + p.vel[i].x + p.vel[i].y + p.vel[i].z)) return false;
  return true;
}

}  // namespace

struct RunDriver::State {
  RunRequest req;
  Clock::time_point wall0 = Clock::now();
  bool restart = false;
  config::RunConfig cfg;
  io::RunDirectory dir{""};
  // Held from before the first read of the directory to the end: one writer per run.
  std::unique_ptr<io::DirectoryLock> lock;
  io::Checkpoint cp;  // restart only
  config::RestartPlan plan;
  RunClock clock;
  std::string used_yaml;

  std::shared_ptr<cl::Runtime> rt;
  potential::PotentialPtr host;
  io::Snapshot state;  // the latest synchronised state downloaded
  std::unique_ptr<DeviceParticles> particles;
  std::unique_ptr<ForceSolver> solver;
  std::unique_ptr<DeviceHostField> field;
  std::unique_ptr<BlockStepIntegrator> integrator;
  ReferenceAnchor anchor;
  std::unique_ptr<Diagnostics> diagnostics;
  std::unique_ptr<RunOutputs> outputs;
  std::unique_ptr<StopConditions> stops;

  bool owns_directory = false;  // status.json may be written (the run took the directory over)
  double earlier_wall_s = 0;    // spent by earlier invocations of this run
  double last_drift = 0;
  double observing_s = 0, checkpoint_s = 0;  // this invocation's, for the summary

  // ---- set up
  // Reads the configuration (and, for a restart, the checkpoint); false when a
  // restarted run has already reached its t_end.
  bool read_configuration();
  void build_modules(const Scenario& sc);
  void set_up_new();
  void set_up_restart();
  void lock_directory();
  void take_over_directory(bool append_diagnostics);
  // ---- step, observe, checkpoint
  void step();  // to the next synchronisation point
  void observe(bool diagnostics_row, bool snapshot);
  // The potentials (4th component) of a device array, through buffers kept between rows.
  void potentials_of(const cl::DeviceArray<cl_double4>& acc, std::vector<double>& phi);
  std::vector<cl_double4> acc_read;
  std::vector<double> phi_self, phi_ext;
  void checkpoint();

  double wall_seconds() const { return std::chrono::duration<double>(Clock::now() - wall0).count(); }
  void write_status(const char* state_word, const std::string& reason = "", const std::string& error = "") const;
  RunSummary loop();
};

bool RunDriver::State::read_configuration() {
  restart = !req.restart_dir.empty();
  if (!restart) {
    cfg = req.config_path.empty() ? config::RunConfig::quick_demo() : config::RunConfig::load(req.config_path, req.overrides);
    if (req.config_path.empty()) cfg.apply_overrides(req.overrides);
    dir = io::RunDirectory(req.out_dir.empty() ? cfg.string("Output", "directory") : req.out_dir);
    clock = RunClock::from_config(cfg);
    return true;
  }
  dir = io::RunDirectory(req.restart_dir);
  if (dir.exists()) lock_directory();  // (a missing one: read_latest_checkpoint says so)
  cp = io::read_latest_checkpoint(dir.path());
  if (!cp.note.empty()) std::fprintf(req.log, "%s\n", cp.note.c_str());
  cfg = config::RunConfig::from_yaml(cp.config_yaml, dir.used_parameters(), req.overrides);
  plan = config::plan_restart(config::RunConfig::from_yaml(cp.config_yaml, dir.used_parameters()), cfg, cp.integer("Step"));
  // The levels a checkpoint stores count from its own longest step: a checkpoint written
  // before Integration:long_levels existed ran without (its saved parameters read today's
  // default), so a different count chooses the levels afresh.
  const std::int64_t saved_long = cp.has("LongLevels") ? cp.integer("LongLevels") : 0;
  if (!cfg.boolean("Integration", "fixed_step") && saved_long != cfg.integer("Integration", "long_levels") && !plan.relevel) {
    plan.relevel = true;
    plan.changes.push_back("Integration:long_levels " + std::to_string(saved_long) + " (the checkpoint's) -> " +
                           cfg.text("Integration", "long_levels"));
  }
  clock = RunClock::from_config(cfg);
  clock.step = plan.step;
  if (clock.done()) {
    std::fprintf(req.log, "the run in %s is done: it reached Integration:t_end = %s Gyr; nothing to do (raise it, "
                 "-P Integration:t_end=..., to continue)\n", dir.path().c_str(), cfg.text("Integration", "t_end").c_str());
    return false;
  }
  return true;
}

void RunDriver::State::build_modules(const Scenario& sc) {
  host = sc.host;
  state = sc.initial;
  state.parameters = cfg.flat();
  const std::size_t n = state.particles.size();
  particles = std::make_unique<DeviceParticles>(*rt, state.particles);
  const auto solvers = ForceSolverSettings::from_config(cfg);
  solver = make_force_solver(rt, solvers, n);
  if (host) field = std::make_unique<DeviceHostField>(rt, potential::FieldTable::from_potential(*host));
  integrator = std::make_unique<BlockStepIntegrator>(rt, *solver, *particles, units::G, BlockStepConfig::from_config(cfg),
                                                     field.get());
  diagnostics = std::make_unique<Diagnostics>(rt, units::G, solvers);
  outputs = std::make_unique<RunOutputs>(dir, OutputSettings::from_config(cfg));
}

void RunDriver::State::set_up_new() {
  // The device first: a bad --device or an oversized run must not leave a directory behind.
  rt = cl::Runtime::open(req.device);
  check_fits(cfg, rt->info());
  std::error_code ec;
  std::filesystem::create_directories(dir.path(), ec);  // (prepare_new names what stands in the way)
  if (dir.exists()) lock_directory();
  dir.prepare_new(cfg.boolean("Output", "overwrite"));
  owns_directory = true;
  used_yaml = cfg.to_yaml(true);
  dir.write_text(dir.used_parameters(), used_yaml);
  write_status("running");
  const Scenario sc = build_scenario(cfg);
  for (const auto& line : sc.log) std::fprintf(req.log, "%s\n", line.c_str());
  build_modules(sc);
  // The float32 force arithmetic uses positions relative to a particle at the GC's (or
  // the subhalo's) centre, refreshed every step and re-chosen at each observation.
  anchor.choose(state);
  integrator->set_reference(anchor.position(*rt, *particles));
  take_over_directory(false);
  integrator->prepare();
  observe(true, true);
}

void RunDriver::State::set_up_restart() {
  rt = cl::Runtime::open(req.device);
  Scenario sc;
  sc.host = potential::make_host_galaxy(cfg);
  sc.initial = cp.state;
  build_modules(sc);
  // Every module takes its state back; nothing is computed yet and nothing in the
  // directory has changed, so a refused checkpoint leaves the run as it was.
  try {
    anchor.restore(cp);
    const std::uint64_t tick = static_cast<std::uint64_t>(clock.step) << integrator->config().max_level;
    integrator->restore(cp, tick, plan.relevel);
    solver->restore(cp);
    diagnostics->restore(cp);
    outputs->restore(cp);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot restart from the checkpoint in " + dir.path() + ": " + e.what());
  }
  integrator->set_reference(anchor.position(*rt, *particles));
  // Said once the checkpoint was found usable (a refusal is the one line of the error).
  for (const auto& change : plan.changes) std::fprintf(req.log, "restart: %s\n", change.c_str());
  if (!cp.has("ForceSolver")) {
    // Written before the solver was recorded: only auto's change of choice is worth a line.
    if (cfg.string("Gravity", "solver") == "auto" && solver->name() == "fmm")
      std::fprintf(req.log, "restart: the run goes on with the fmm, Gravity:solver auto's choice at this size since "
                            "2026-12-24 (the tree's before; the checkpoint does not record which it ran with)\n");
  } else if (cp.integer("ForceSolver") != static_cast<std::int64_t>(parse_solver_kind(solver->name()))) {
    const auto before = static_cast<SolverKind>(cp.integer("ForceSolver"));
    std::fprintf(req.log, "restart: self-gravity by the %s from here on (the run so far: %s; Gravity:solver %s)\n",
                 solver->name().c_str(), solver_kind_name(before).c_str(), cfg.string("Gravity", "solver").c_str());
  }
  if (plan.relevel) std::fprintf(req.log, "restart: the step hierarchy changed; every block level is chosen afresh\n");
  earlier_wall_s = previous_wall_seconds(dir);
  owns_directory = true;
  used_yaml = cfg.to_yaml(true);
  dir.write_text(dir.used_parameters(), used_yaml);
  take_over_directory(true);
  write_status("running");
  // The forces at the checkpoint's time, at the reference point they were computed with.
  integrator->prepare();
}

void RunDriver::State::lock_directory() { lock = io::DirectoryLock::acquire(dir.path(), "gcstream run", true); }

void RunDriver::State::take_over_directory(bool append_diagnostics) {
  std::fprintf(req.log, "device: %s (%s); %zu particles, %s gravity; output in %s\n", rt->info().name.c_str(),
               rt->info().platform.c_str(), state.particles.size(), solver->name().c_str(), dir.path().c_str());
  std::fflush(req.log);
  // A restart cuts the rows written after its checkpoint: they are written again.
  outputs->open_diagnostics(append_diagnostics, clock.time_gyr());
  stops = std::make_unique<StopConditions>(dir, CheckpointPolicy::from_config(cfg));
}

void RunDriver::State::step() {
  // To the next synchronisation: an output, or the end of the longest step (with
  // long_levels; a stop or a checkpoint waits for it, at most dt_max * 2^long_levels).
  const long longest = 1L << integrator->config().long_levels;
  const long next = std::min(outputs->next_due(clock.step, clock.total_steps), (clock.step / longest + 1) * longest);
  integrator->advance(next - clock.step);
  clock.step = next;
}

void RunDriver::State::observe(bool diagnostics_row, bool snapshot) {
  const double t0 = wall_seconds();
  state.time = clock.time();
  particles->download(*rt, state.particles);
  if (!finite_state(state.particles))
    throw std::runtime_error("the run produced NaN or infinite positions at t = " + std::to_string(clock.time_gyr()) +
                             " Gyr; the last good checkpoint and snapshots are kept in " + dir.path());
  if (diagnostics_row || snapshot) {
    anchor.choose(state);
    potentials_of(integrator->acc_pot(), phi_self);
    if (field) potentials_of(integrator->external_acc(), phi_ext);
    auto row = diagnostics->measure(state, phi_self, phi_ext, snapshot);
    row.wall_seconds = wall_seconds();
    outputs->write_diagnostics(row);
    last_drift = row.energy_drift;
  }
  if (snapshot) outputs->write_snapshot(state);
  observing_s += wall_seconds() - t0;
}

void RunDriver::State::potentials_of(const cl::DeviceArray<cl_double4>& acc, std::vector<double>& phi) {
  acc_read.resize(acc.size());
  acc.read(*rt, acc_read.data(), acc_read.size());
  phi.resize(acc_read.size());
  for (std::size_t i = 0; i < phi.size(); ++i) phi[i] = acc_read[i].s[3];
}

void RunDriver::State::checkpoint() {
  const double t0 = wall_seconds();
  io::Checkpoint c;
  c.state = state;
  c.state.time = clock.time();
  c.config_yaml = used_yaml;
  clock.dump(c);
  integrator->dump(c);
  solver->dump(c);
  // The solver as its SolverKind: auto may resolve to another one in a later version,
  // and a restart then says so.
  c.integers["ForceSolver"] = static_cast<std::int64_t>(parse_solver_kind(solver->name()));
  anchor.dump(c);
  diagnostics->dump(c);
  outputs->dump(c);
  io::write_checkpoint(dir.path(), c);
  stops->checkpoint_written();
  write_status("running");
  checkpoint_s += wall_seconds() - t0;
}

void RunDriver::State::write_status(const char* state_word, const std::string& reason, const std::string& error) const {
  RunStatus st;
  st.state = state_word;
  st.t_gyr = clock.time_gyr();
  st.t_end_gyr = clock.end_gyr();
  st.wall_s = earlier_wall_s + wall_seconds();
  st.step = clock.step;
  st.reason = reason;
  st.error = error;
  st.restartable = dir.has_checkpoint();
  run::write_status(dir, st);
}

RunSummary RunDriver::State::loop() {
  Progress progress(clock.end_gyr(), req.log, clock.time_gyr());
  const long first_step = clock.step;
  const std::uint64_t substeps0 = integrator->substeps(), evaluations0 = integrator->particle_force_evaluations();
  const ForceTimes times0 = integrator->force_times();
  const double loop0 = wall_seconds(), observing0 = observing_s, checkpoint0 = checkpoint_s;
  StopReason stop = StopReason::none;
  while (!clock.done()) {
    step();
    const bool snap = outputs->snapshot_due(clock.step, clock.total_steps);
    const bool diag = outputs->diagnostics_due(clock.step);
    // At t_end the run is done: nothing stops it there.
    stop = clock.done() ? StopReason::none : stops->check();
    if (diag || snap) observe(diag, snap);
    // After observe's re-anchoring, so that a checkpoint's anchor made the reference.
    integrator->set_reference(anchor.position(*rt, *particles));
    progress.update(clock.time_gyr(),
                    run_progress_detail(clock.time_gyr(), clock.end_gyr(),
                                        (clock.step - first_step) / std::max(1e-9, progress.elapsed_seconds())));
    if (stop != StopReason::none || (!clock.done() && stops->checkpoint_due())) {
      if (!(diag || snap)) observe(false, false);
      checkpoint();
      if (stop != StopReason::none) break;
    }
  }
  progress.finish();
  if (stop == StopReason::none) checkpoint();
  write_status(stop == StopReason::none ? "done" : "interrupted", reason_word(stop));
  RunSummary sum;
  sum.directory = dir.path();
  sum.particles = state.particles.size();
  sum.t_end_gyr = clock.time_gyr();
  sum.steps = clock.step;
  sum.wall_seconds = wall_seconds();
  sum.steps_run = clock.step - first_step;
  sum.substeps = integrator->substeps() - substeps0;
  sum.force_evaluations = integrator->particle_force_evaluations() - evaluations0;
  sum.force_times = integrator->force_times().since(times0);
  sum.observing_seconds = observing_s - observing0;
  sum.checkpoint_seconds = checkpoint_s - checkpoint0;
  sum.loop_seconds = wall_seconds() - loop0;
  sum.energy_drift = last_drift;
  {
    const auto& config = integrator->config();
    std::vector<std::size_t> count(integrator->deepest_level() + 1, 0);
    for (auto l : integrator->levels()) ++count[l];
    const double longest_myr = config.dt_max * units::time_unit_myr * static_cast<double>(1L << config.long_levels);
    for (std::size_t k = 0; k < count.size(); ++k)
      if (count[k] > 0) sum.steps_at_end.emplace_back(longest_myr / static_cast<double>(1L << k), count[k]);
  }
  sum.snapshots = outputs->snapshots();
  sum.end = stop == StopReason::none ? RunEnd::done : RunEnd::interrupted;
  sum.stop_reason = reason_word(stop);
  return sum;
}

RunDriver::RunDriver(RunRequest request) : s_(std::make_unique<State>()) { s_->req = std::move(request); }

RunDriver::~RunDriver() = default;

RunSummary RunDriver::run() {
  // From the first moment: a batch system's SIGTERM during the set-up (device, initial
  // conditions; seconds) must stop the run at its first step, not kill it.
  install_stop_handlers();
  try {
    if (!s_->read_configuration()) {
      // Done already: nothing changes, unless its status was lost or damaged since (then
      // it says done again; this invocation's moment is not the run's time).
      if (recorded_state(s_->dir) != "done") {
        s_->earlier_wall_s = previous_wall_seconds(s_->dir);
        s_->wall0 = Clock::now();
        s_->write_status("done");
      }
      RunSummary sum;
      sum.directory = s_->dir.path();
      sum.t_end_gyr = s_->clock.time_gyr();
      sum.steps = s_->clock.step;
      sum.end = RunEnd::already_done;
      return sum;
    }
    if (s_->restart) s_->set_up_restart();
    else s_->set_up_new();
    return s_->loop();
  } catch (const std::exception& e) {
    if (s_->owns_directory) {
      try {
        s_->write_status("failed", "", e.what());
      } catch (const std::exception&) {
        // The original error is the one to report.
      }
    }
    throw;
  }
}

}  // namespace gcstream::run
