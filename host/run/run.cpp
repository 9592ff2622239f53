#include "run/run.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "cl/runtime.h"
#include "io/checkpoint.h"
#include "io/config.h"
#include "io/restart_settings.h"
#include "potential/device_table.h"
#include "run/diagnostics.h"
#include "run/force_reference.h"
#include "run/output_dir.h"
#include "run/progress.h"
#include "run/scenario.h"
#include "run/stop_signal.h"
#include "sim/block_step.h"
#include "sim/direct_solver.h"
#include "sim/force_solver_choice.h"
#include "sim/host_field.h"
#include "units.h"

namespace gcstream::run {
namespace {

using Clock = std::chrono::steady_clock;

std::string snapshot_name(const std::string& dir, std::size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "snapshot_%03zu.hdf5", k);
  return (std::filesystem::path(dir) / buf).string();
}

std::unique_ptr<ForceSolver> make_solver(const io::RunConfig& cfg, std::shared_ptr<cl::Runtime> rt, std::size_t n) {
  TreeConfig tree;
  tree.theta = cfg.real("Gravity", "theta");
  FmmConfig fmm;
  fmm.theta = cfg.real("Gravity", "fmm_theta");
  SolverKind kind = parse_solver_kind(cfg.string("Gravity", "solver"));
  // Gravity:direct_max_particles decides "auto".
  if (kind == SolverKind::automatic)
    kind = n > static_cast<std::size_t>(cfg.integer("Gravity", "direct_max_particles")) ? SolverKind::tree
                                                                                      : SolverKind::direct;
  return make_force_solver(rt, kind, n, tree, fmm);
}

// Positions, velocities and both potentials of the synchronised state, downloaded.
struct Synced {
  std::vector<double> phi_self, phi_ext;
};

Synced download(cl::Runtime& rt, const DeviceParticles& dp, const BlockStepIntegrator& integ, bool has_host,
                io::Snapshot& state) {
  dp.download(rt, state.particles);
  Synced s;
  const auto a = integ.acc_pot().read(rt);
  s.phi_self.resize(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) s.phi_self[i] = a[i].s[3];
  if (has_host) {
    const auto e = integ.external_acc().read(rt);
    s.phi_ext.resize(e.size());
    for (std::size_t i = 0; i < e.size(); ++i) s.phi_ext[i] = e[i].s[3];
  }
  return s;
}

// Refuses, before sampling anything, a configuration whose particles cannot fit on the
// device (state, forces, field and solver buffers: about 256 bytes per particle).
void check_fits(const io::RunConfig& cfg, const cl::DeviceInfo& device) {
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

unsigned finest_level(const io::RunConfig& cfg) {
  return cfg.boolean("Integration", "fixed_step") ? 0 : static_cast<unsigned>(cfg.integer("Integration", "levels"));
}

bool finite_state(const Particles& p) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!std::isfinite(p.pos[i].x + p.pos[i].y + p.pos[i].z + p.vel[i].x + p.vel[i].y + p.vel[i].z)) return false;
  return true;
}

}  // namespace

RunSummary run_simulation(const RunRequest& req) {
  const auto wall0 = Clock::now();
  const bool restart = !req.restart_dir.empty();
  io::Checkpoint cp;
  io::RunConfig cfg;
  io::RestartPlan plan;
  std::string dir;
  if (restart) {
    dir = req.restart_dir;
    cp = io::read_latest_checkpoint(dir);
    if (!cp.note.empty()) std::fprintf(req.log, "%s\n", cp.note.c_str());
    cfg = io::RunConfig::from_yaml(cp.config_yaml, dir + "/used_parameters.yaml", req.overrides);
    plan = io::plan_restart(io::RunConfig::from_yaml(cp.config_yaml, dir + "/used_parameters.yaml"), cfg, cp.step);
    for (const auto& change : plan.changes) std::fprintf(req.log, "restart: %s\n", change.c_str());
    const std::string bad_levels = block_levels_problem(cp.levels, cp.state.particles.size(), finest_level(cfg));
    if (!plan.relevel && !bad_levels.empty())
      throw std::runtime_error("cannot restart from the checkpoint in " + dir + ": " + bad_levels);
    if (plan.relevel) std::fprintf(req.log, "restart: the step hierarchy changed; every block level is chosen afresh\n");
  } else {
    cfg = req.config_path.empty() ? io::RunConfig::quick_demo() : io::RunConfig::load(req.config_path, req.overrides);
    if (req.config_path.empty()) cfg.apply_overrides(req.overrides);
    dir = req.out_dir.empty() ? cfg.string("Output", "directory") : req.out_dir;
  }
  // The device first: a bad --device or an oversized run must not leave a directory behind.
  auto rt = cl::Runtime::open(req.device);
  if (!restart) {
    check_fits(cfg, rt->info());
    prepare_output_directory(dir, cfg.boolean("Output", "overwrite"));
  }
  const std::string used = cfg.to_yaml(true);
  write_text_atomically(dir + "/used_parameters.yaml", used);

  // Initial state: the checkpoint, or the scenario.
  Scenario sc;
  if (restart) {
    sc.host = make_host(cfg);
    sc.initial = cp.state;
  } else {
    sc = build_scenario(cfg);
    for (const auto& line : sc.log) std::fprintf(req.log, "%s\n", line.c_str());
  }
  io::Snapshot state = sc.initial;
  state.parameters = cfg.flat();
  const std::size_t n = state.particles.size();

  DeviceParticles dp(*rt, state.particles);
  auto solver = make_solver(cfg, rt, n);
  std::fprintf(req.log, "device: %s (%s); %zu particles, %s gravity; output in %s\n", rt->info().name.c_str(),
               rt->info().platform.c_str(), n, solver->name().c_str(), dir.c_str());
  std::fflush(req.log);
  std::unique_ptr<DeviceHostField> field;
  if (sc.host) field = std::make_unique<DeviceHostField>(rt, potential::FieldTable::from_galpot(*sc.host));

  BlockStepConfig bc;
  bc.dt_max = cfg.real("Integration", "dt_max") / units::time_unit_myr;
  bc.max_level = finest_level(cfg);
  bc.eta = cfg.real("Integration", "eta");
  bc.host_orbit_criterion = cfg.boolean("Integration", "host_orbit_criterion");
  BlockStepIntegrator integ(rt, *solver, dp, units::G, bc, field.get());

  // The float32 force arithmetic uses positions relative to a particle at the GC's (or
  // the subhalo's) centre, refreshed every step and re-chosen at each observation.
  std::size_t anchor = restart && cp.reference_anchor >= 0 ? static_cast<std::size_t>(cp.reference_anchor)
                                                           : reference_anchor(state);
  // `used_reference` is the point the forces at the current time were computed with
  // (the one before the latest refresh): a checkpoint stores it so that a restart
  // recomputes exactly those forces.
  Vec3 reference, used_reference;
  auto refresh_reference = [&] {
    cl_double4 x;
    dp.pos.read(*rt, &x, 1, anchor);
    used_reference = reference;
    reference = {x.s[0], x.s[1], x.s[2]};
    integ.set_reference(reference);
  };
  refresh_reference();
  used_reference = reference;

  const double t_end = cfg.real("Integration", "t_end") / units::time_unit_gyr;
  const long total_steps = std::max(1L, std::lround(t_end / bc.dt_max));
  const long snap_every = std::max(1L, std::lround(cfg.real("Output", "snapshot_interval") / units::time_unit_gyr / bc.dt_max));
  const long diag_every = std::max(1L, std::lround(cfg.real("Output", "diagnostics_interval") / units::time_unit_myr / bc.dt_max));
  const double checkpoint_every_s = 60 * cfg.real("Output", "checkpoint_interval");

  long step = 0;
  std::size_t snapshots = restart ? cp.snapshot_count : 0;
  Diagnostics diagnostics(rt, units::G);
  if (restart) {
    step = plan.step;
    integ.set_reference({cp.reference[0], cp.reference[1], cp.reference[2]});
    const std::uint64_t tick = static_cast<std::uint64_t>(step) << bc.max_level;
    try {
      if (plan.relevel) integ.resume(tick);
      else integ.restore(tick, cp.levels);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error("cannot restart from the checkpoint in " + dir + ": " + e.what());
    }
    integ.set_reference(reference);
    diagnostics.set_initial_energy(cp.energy0);
  }
  DiagnosticsCsv csv(dir + "/diagnostics.csv", restart);
  auto checkpoint = [&] {
    io::Checkpoint c;
    c.state = state;
    c.state.time = step * bc.dt_max;
    c.step = step;
    c.levels = integ.levels();
    c.snapshot_count = static_cast<std::uint32_t>(snapshots);
    c.config_yaml = used;
    c.reference[0] = used_reference.x;
    c.reference[1] = used_reference.y;
    c.reference[2] = used_reference.z;
    c.reference_anchor = static_cast<std::int64_t>(anchor);
    c.energy0 = diagnostics.initial_energy();
    io::write_checkpoint(dir, c);
  };
  double last_drift = 0;
  auto observe = [&](bool diag, bool snap) {
    state.time = step * bc.dt_max;
    const Synced s = download(*rt, dp, integ, field != nullptr, state);
    if (!finite_state(state.particles))
      throw std::runtime_error("the run produced NaN or infinite positions at t = " +
                               std::to_string(state.time * units::time_unit_gyr) +
                               " Gyr; the last good checkpoint and snapshots are kept in " + dir);
    if (diag || snap) {
      anchor = reference_anchor(state);
      auto row = diagnostics.measure(state, s.phi_self, s.phi_ext, snap);
      row.wall_seconds = std::chrono::duration<double>(Clock::now() - wall0).count();
      csv.write(row);
      last_drift = row.energy_drift;
    }
    if (snap) io::write_snapshot(snapshot_name(dir, snapshots++), state);
  };

  install_stop_handlers();
  integ.prepare();
  if (!restart) observe(true, true);
  Progress progress(t_end * units::time_unit_gyr, req.log, step * bc.dt_max * units::time_unit_gyr);
  auto last_checkpoint = Clock::now();
  bool interrupted = false;
  const long first_step = step;
  while (step < total_steps) {
    integ.advance(1);
    ++step;
    const bool snap = step % snap_every == 0 || step == total_steps;
    const bool diag = step % diag_every == 0;
    if (diag || snap || stop_requested()) observe(diag, snap);
    refresh_reference();  // after observe's re-anchoring, so a checkpoint's anchor made `reference`
    progress.update(step * bc.dt_max * units::time_unit_gyr,
                    run_progress_detail(step * bc.dt_max * units::time_unit_gyr, t_end * units::time_unit_gyr,
                                        (step - first_step) / std::max(1e-9, progress.elapsed_seconds())));
    const bool due = std::chrono::duration<double>(Clock::now() - last_checkpoint).count() > checkpoint_every_s;
    if (stop_requested() || due) {
      if (!(diag || snap)) observe(false, false);
      checkpoint();
      last_checkpoint = Clock::now();
      if (stop_requested()) {
        interrupted = true;
        break;
      }
    }
  }
  progress.finish();
  if (!interrupted) checkpoint();
  RunSummary sum;
  sum.directory = dir;
  sum.particles = n;
  sum.t_end_gyr = step * bc.dt_max * units::time_unit_gyr;
  sum.steps = step;
  sum.wall_seconds = std::chrono::duration<double>(Clock::now() - wall0).count();
  sum.energy_drift = last_drift;
  sum.snapshots = snapshots;
  sum.interrupted = interrupted;
  return sum;
}

}  // namespace gcstream::run
