#pragma once
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cl/runtime.h"
#include "io/checkpoint.h"
#include "io/snapshot.h"
#include "gravity/force_solver.h"
#include "gravity/force_solver_choice.h"

namespace gcstream::run {

// One row of the run's diagnostics (docs/physics.md#diagnostics). NaN where a component is absent.
// The self-bound subhalo mass comes from iterative unbinding in the spherically averaged
// potential of the bound set (every row, ~0.1 s for 1e5 particles), and at snapshot
// times also from the full N-body potential (the tree, ~1 s), as a check on the first.
struct DiagnosticsRow {
  double time_gyr = 0;
  double energy = 0, energy_drift = 0;  // total incl. the host field; (E - E0)/|E0|
  Vec3 gc_centre, subhalo_centre;
  double gc_bound_fraction = NAN;
  double subhalo_mass_3kpc = NAN, subhalo_bound_mass = NAN, subhalo_bound_mass_tree = NAN;
  double r_com = NAN;  // GC centre to subhalo centre, kpc
  double wall_seconds = 0;
};

// Computes the rows from synchronised particles and their potentials. The GC's bound
// fraction comes from iterative unbinding on the stars alone. The unbinding's solver
// follows the run's "auto" rule (ForceSolverSettings::choose) whatever the run's solver,
// but with the tree above direct_max_particles (the subhalo's bound mass as every run
// measured it before auto took the fmm).
class Diagnostics {
 public:
  Diagnostics(std::shared_ptr<cl::Runtime> rt, double G, ForceSolverSettings solvers = {});

  // Checkpoint state: Energy0, the run's initial energy, so that a restarted run
  // continues the drift from it.
  void dump(io::Checkpoint& cp) const;
  void restore(const io::Checkpoint& cp);
  double initial_energy() const { return e0_; }
  // The unbinding's solver settings (auto, the tree above direct_max_particles).
  const ForceSolverSettings& unbinding_solvers() const { return unbinding_; }

  // phi_self / phi_ext: per-particle self-gravity and host potentials.
  DiagnosticsRow measure(const io::Snapshot& state, const std::vector<double>& phi_self,
                         const std::vector<double>& phi_ext, bool with_subhalo_unbinding);

 private:
  double bound_fraction(const Particles& p, const Vec3& centre, int iterations);
  std::shared_ptr<cl::Runtime> rt_;
  double G_;
  ForceSolverSettings unbinding_;
  double e0_ = 0;
  bool have_e0_ = false;
  Particles gc_, dm_;  // each row's GC and DM, their buffers kept between rows
};

// The diagnostics CSV: header once, one flushed row per call, so `tail -f` works.
class DiagnosticsCsv {
 public:
  explicit DiagnosticsCsv(const std::string& path, bool append);
  ~DiagnosticsCsv();
  void write(const DiagnosticsRow& row);

 private:
  std::FILE* f_ = nullptr;
};

// Cuts a diagnostics CSV back to its header and the rows of time <= t_gyr (to the
// printed precision), dropping a last line cut short by a kill; rewritten atomically.
// A missing file is left missing.
void cut_diagnostics_after(const std::string& path, double t_gyr);

}  // namespace gcstream::run
