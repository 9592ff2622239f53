#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "config/run_config.h"
#include "io/checkpoint.h"
#include "external/external_field.h"
#include "integrate/force_evaluation.h"
#include "gravity/force_solver.h"
#include "integrate/leapfrog.h"

namespace gcstream {

struct BlockStepConfig {
  double dt_max = 1e-3;     // internal time units (kpc/(km/s)): the clock's step
  unsigned max_level = 6;   // finest step dt_max / 2^max_level
  // Steps longer than dt_max, up to dt_max * 2^long_levels, for the particles whose
  // criteria allow them (a subhalo's outskirts, dissolved DM): dt_max stays the period
  // on which advance() can end, and everyone is synchronised only where it ends.
  unsigned long_levels = 0;
  double eta = 0.02;        // dt_i = eta sqrt(eps_i / |a_i|)
  // A step longer than dt_max also needs the criterion at long_eta to allow it (>= eta:
  // the plain criterion).
  double long_eta = 0.01;
  // With an external field: also the field's own limit (ExternalField::timestep_limits;
  // the host galaxy's in docs/time-steps.md).
  bool host_orbit_criterion = true;

  // Integration:dt_max (Myr, converted), levels and long_levels (0 with fixed_step), eta,
  // long_eta, host_orbit_criterion.
  static BlockStepConfig from_config(const config::RunConfig& cfg);
};

// Why `levels` (say, from a checkpoint) cannot serve n particles on at most max_level
// levels (a level above it would make its step zero ticks); "" if they can.
std::string block_levels_problem(const std::vector<std::uint8_t>& levels, std::size_t n, unsigned max_level);

// Kick-drift-kick leapfrog with hierarchical block time steps: level k steps with
// dt_k = dt_longest / 2^k, dt_longest = dt_max * 2^long_levels, k in [0, long_levels +
// max_level] (level long_levels is dt_max). Time runs in integer ticks of the finest
// step; every substep drifts all particles to the next tick at which some level ends,
// computes forces (self-gravity from all particles, external field) for the particles
// whose step ends there, closes their step with a half kick, picks their new level (only
// a step that the current tick is a multiple of, that ends by the end of this advance(),
// and at most one level coarser than before), and opens the next step with a half kick.
// At the end of each advance() every particle is synchronised. The integrator owns time
// and levels, not physics.
class BlockStepIntegrator {
 public:
  BlockStepIntegrator(std::shared_ptr<cl::Runtime> rt, ForceSolver& solver, DeviceParticles& particles, double G,
                      BlockStepConfig config, ExternalField* external = nullptr);

  // Forces (and, at a start, levels) at the current synchronised state, so that
  // acc_pot/external_acc are valid before the first step; advance() does this itself
  // when needed. After restore() the forces are computed here, at the reference point
  // the checkpoint's forces were computed with; nothing else computes forces early.
  void prepare();

  // Advances by `steps` steps of dt_max; on return positions and velocities are
  // synchronised and acc_pot/external_acc hold the forces at that time for everyone.
  // No step straddles the end: a particle that asks for a longer one takes shorter
  // steps to meet it (the results depend on where the callers synchronise).
  void advance(long steps);
  // The number of levels below the longest step (long_levels + max_level).
  unsigned deepest_level() const { return config_.long_levels + config_.max_level; }

  double time() const { return static_cast<double>(tick_) * tick_dt_; }
  std::uint64_t tick() const { return tick_; }
  const BlockStepConfig& config() const { return config_; }
  const std::vector<std::uint8_t>& levels() const { return levels_; }
  // The float32 reference point for the force computations from now on.
  void set_reference(const Vec3& r) { reference_ = r; }
  // The one the current forces were computed with (a checkpoint stores it).
  const Vec3& forces_reference() const { return forces_reference_; }

  // Work done so far: force evaluations (active particles summed over substeps) and substeps.
  std::uint64_t particle_force_evaluations() const { return forces_.evaluations(); }
  std::uint64_t substeps() const { return substeps_; }
  const ForceTimes& force_times() const { return forces_.times(); }

  const cl::DeviceArray<cl_double4>& acc_pot() const { return forces_.acc_pot(); }
  const cl::DeviceArray<cl_double4>& external_acc() const { return forces_.external_acc(); }

  // Checkpoint state: Levels (per particle) and ReferenceX/Y/Z (forces_reference).
  void dump(io::Checkpoint& cp) const;
  // Takes the state of a checkpoint at `tick` (a full step); the forces follow in
  // prepare(). With relevel (the step hierarchy changed) every level is chosen afresh
  // there, as at a start. Throws std::invalid_argument (one line) for levels that do
  // not fit this configuration (wrong count, a level above max_level) or a tick
  // between full steps.
  void restore(const io::Checkpoint& cp, std::uint64_t tick, bool relevel);

 private:
  void forces(const ActiveSet& active, const Vec3& reference);
  void kick(const ActiveSet& active, double factor);
  // free_choice: the first choice, any level; otherwise at most one level coarser than now.
  void choose_levels(const ActiveSet& active, const std::vector<std::uint32_t>& indices, bool free_choice);
  // The coarsest level whose step the current tick is a multiple of.
  unsigned aligned_level() const;
  // The coarsest level whose step ends by tick `end` (from the current tick).
  unsigned level_ending_by(std::uint64_t end) const;
  // Raises every level to at least level_ending_by(end): before the opening kicks.
  void fit_levels_to(std::uint64_t end);
  void start(const Vec3& reference);

  std::shared_ptr<cl::Runtime> rt_;
  DeviceParticles& p_;
  BlockStepConfig config_;
  Leapfrog leapfrog_;
  ForceEvaluation forces_;
  ::cl::Kernel kick_levels_, desired_levels_;
  cl::DeviceArray<cl_uchar> level_buf_, desired_buf_;
  cl::DeviceArray<cl_double> external_dt_;  // the external field's step limits, per active particle
  std::vector<std::uint8_t> levels_;
  ActiveSet all_, subset_;
  Vec3 reference_, forces_reference_;
  std::uint64_t tick_ = 0, ticks_per_step_ = 1;  // ticks per dt_max
  std::uint64_t ticks_longest_ = 1;                // ticks per dt_max * 2^long_levels
  std::uint64_t end_ = 0;                          // where the running advance() ends (0: none)
  double dt_longest_ = 0;
  double tick_dt_ = 0;
  // What prepare() still has to do: a start (forces and a free choice of levels), the
  // same for a restored state (relevel), or a restored state's forces with its levels.
  enum class Pending { start, relevel, forces, nothing } pending_ = Pending::start;
  bool opening_pending_ = false;  // at a sync point, the opening half kicks are still to do
  std::uint64_t substeps_ = 0;
};

}  // namespace gcstream
