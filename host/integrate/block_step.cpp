#include "integrate/block_step.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "cl/error.h"
#include "units.h"
#include "util/round_up.h"

namespace gcstream {

std::string block_levels_problem(const std::vector<std::uint8_t>& levels, std::size_t n, unsigned max_level) {
  if (levels.size() != n)
    return std::to_string(levels.size()) + " block levels for " + std::to_string(n) + " particles";
  for (std::size_t i = 0; i < n; ++i)
    if (levels[i] > max_level)
      return "particle " + std::to_string(i) + " on block level " + std::to_string(levels[i]) +
             ", above the configured maximum " + std::to_string(max_level) +
             " (Integration:levels + long_levels)";
  return "";
}

BlockStepIntegrator::BlockStepIntegrator(std::shared_ptr<cl::Runtime> rt, ForceSolver& solver,
                                         DeviceParticles& particles, double G, BlockStepConfig config,
                                         ExternalField* external)
    : rt_(rt),
      p_(particles),
      config_(config),
      leapfrog_(rt),
      forces_(*rt, solver, particles, G, external),
      level_buf_(*rt, particles.n, "block levels"),
      desired_buf_(*rt, particles.n, "desired block levels"),
      external_dt_(*rt, particles.n, "external-field step limits"),
      levels_(particles.n, 0),
      all_(ActiveSet::everyone(*rt, particles.n)) {
  if (!(config_.dt_max > 0) || deepest_level() > 30 || !(config_.eta > 0) || !(config_.long_eta > 0))
    throw std::invalid_argument("block steps need dt_max > 0, eta > 0, long_eta > 0 and at most 30 levels with long_levels");
  ticks_per_step_ = std::uint64_t{1} << config_.max_level;
  ticks_longest_ = std::uint64_t{1} << deepest_level();
  tick_dt_ = config_.dt_max / static_cast<double>(ticks_per_step_);
  dt_longest_ = config_.dt_max * static_cast<double>(std::uint64_t{1} << config_.long_levels);
  const auto& program = rt_->program({"common.cl", "leapfrog.cl"}, "");
  cl::checked("creating the block-step kernels", [&] {
    kick_levels_ = ::cl::Kernel(program, "kick_levels");
    desired_levels_ = ::cl::Kernel(program, "desired_levels");
  });
}

BlockStepConfig BlockStepConfig::from_config(const config::RunConfig& cfg) {
  BlockStepConfig c;
  c.dt_max = cfg.real("Integration", "dt_max") / units::time_unit_myr;
  const bool fixed = cfg.boolean("Integration", "fixed_step");
  c.max_level = fixed ? 0 : static_cast<unsigned>(cfg.integer("Integration", "levels"));
  c.long_levels = fixed ? 0 : static_cast<unsigned>(cfg.integer("Integration", "long_levels"));
  c.eta = cfg.real("Integration", "eta");
  c.long_eta = cfg.real("Integration", "long_eta");
  c.host_orbit_criterion = cfg.boolean("Integration", "host_orbit_criterion");
  return c;
}

void BlockStepIntegrator::forces(const ActiveSet& active, const Vec3& reference) {
  forces_.compute(active, reference);
  forces_reference_ = reference;
}

void BlockStepIntegrator::kick(const ActiveSet& active, double factor) {
  cl::checked("running the block-step kick", [&] {
    int a = 0;
    kick_levels_.setArg(a++, static_cast<cl_uint>(active.count));
    kick_levels_.setArg(a++, active.index.buffer());
    kick_levels_.setArg(a++, static_cast<cl_int>(active.all ? 0 : 1));
    kick_levels_.setArg(a++, p_.vel.buffer());
    kick_levels_.setArg(a++, forces_.acc_pot().buffer());
    kick_levels_.setArg(a++, forces_.external_acc().buffer());
    kick_levels_.setArg(a++, static_cast<cl_int>(forces_.has_external() ? 1 : 0));
    kick_levels_.setArg(a++, level_buf_.buffer());
    kick_levels_.setArg(a++, dt_longest_);
    kick_levels_.setArg(a++, factor);
    rt_->queue().enqueueNDRangeKernel(kick_levels_, ::cl::NullRange, ::cl::NDRange(round_up(active.count, 64)),
                                      ::cl::NullRange);
  });
}

void BlockStepIntegrator::choose_levels(const ActiveSet& active, const std::vector<std::uint32_t>& indices,
                                        bool free_choice) {
  const bool field_limit = forces_.has_external() && config_.host_orbit_criterion;
  if (field_limit) forces_.external()->timestep_limits(p_, active, forces_.external_acc(), config_.eta, external_dt_);
  cl::checked("running the time-step criterion", [&] {
    int a = 0;
    desired_levels_.setArg(a++, static_cast<cl_uint>(active.count));
    desired_levels_.setArg(a++, active.index.buffer());
    desired_levels_.setArg(a++, static_cast<cl_int>(active.all ? 0 : 1));
    desired_levels_.setArg(a++, forces_.acc_pot().buffer());
    desired_levels_.setArg(a++, p_.softening.buffer());
    desired_levels_.setArg(a++, external_dt_.buffer());
    desired_levels_.setArg(a++, static_cast<cl_int>(field_limit ? 1 : 0));
    desired_levels_.setArg(a++, config_.eta);
    desired_levels_.setArg(a++, dt_longest_);
    desired_levels_.setArg(a++, static_cast<cl_uint>(deepest_level()));
    desired_levels_.setArg(a++, static_cast<cl_uint>(config_.long_levels));
    desired_levels_.setArg(a++, config_.long_eta / config_.eta);
    desired_levels_.setArg(a++, desired_buf_.buffer());
    rt_->queue().enqueueNDRangeKernel(desired_levels_, ::cl::NullRange,
                                      ::cl::NDRange(round_up(active.count, 64)), ::cl::NullRange);
  });
  std::vector<cl_uchar> desired(active.count);
  desired_buf_.read(*rt_, desired.data(), active.count);
  // Within an advance(), also a step that ends by its end (at its end: the next call's
  // fit_levels_to).
  const unsigned aligned = std::max(aligned_level(), end_ > tick_ ? level_ending_by(end_) : 0u);
  for (std::size_t k = 0; k < active.count; ++k) {
    const std::size_t i = active.all ? k : indices[k];
    unsigned level = desired[k];
    if (!free_choice) level = std::max<unsigned>(level, levels_[i] > 0 ? levels_[i] - 1u : 0u);
    levels_[i] = static_cast<std::uint8_t>(std::max(level, aligned));
  }
  level_buf_.write(*rt_, levels_);
}

unsigned BlockStepIntegrator::aligned_level() const {
  unsigned aligned = 0;
  while (aligned < deepest_level() && tick_ % (ticks_longest_ >> aligned) != 0) ++aligned;
  return aligned;
}

unsigned BlockStepIntegrator::level_ending_by(std::uint64_t end) const {
  unsigned level = 0;
  while (level < deepest_level() && tick_ + (ticks_longest_ >> level) > end) ++level;
  return level;
}

void BlockStepIntegrator::fit_levels_to(std::uint64_t end) {
  const auto least = static_cast<std::uint8_t>(level_ending_by(end));
  if (least == 0) return;  // every level fits (always without long_levels): no scan
  bool changed = false;
  for (auto& l : levels_)
    if (l < least) l = least, changed = true;
  if (changed) level_buf_.write(*rt_, levels_);
}

void BlockStepIntegrator::start(const Vec3& reference) {
  forces(all_, reference);
  choose_levels(all_, {}, true);
  opening_pending_ = true;
}

void BlockStepIntegrator::prepare() {
  if (pending_ == Pending::start) start(reference_);
  // A restored state: its forces at the reference point the checkpoint stored.
  else if (pending_ == Pending::relevel) start(forces_reference_);
  else if (pending_ == Pending::forces) forces(all_, forces_reference_), opening_pending_ = true;
  pending_ = Pending::nothing;
}

void BlockStepIntegrator::dump(io::Checkpoint& cp) const {
  cp.per_particle["Levels"] = levels_;
  cp.integers["LongLevels"] = config_.long_levels;
  cp.reals["ReferenceX"] = forces_reference_.x;
  cp.reals["ReferenceY"] = forces_reference_.y;
  cp.reals["ReferenceZ"] = forces_reference_.z;
}

void BlockStepIntegrator::restore(const io::Checkpoint& cp, std::uint64_t tick, bool relevel) {
  if (tick % ticks_per_step_ != 0) throw std::invalid_argument("restore: checkpoints are taken at full steps");
  if (!relevel) {
    const std::vector<std::uint8_t>& levels = cp.bytes("Levels");
    const std::string problem = block_levels_problem(levels, p_.n, deepest_level());
    if (!problem.empty()) throw std::invalid_argument(problem);
    levels_ = levels;
    level_buf_.write(*rt_, levels_);
  }
  tick_ = tick;
  forces_reference_ = {cp.real("ReferenceX"), cp.real("ReferenceY"), cp.real("ReferenceZ")};
  pending_ = relevel ? Pending::relevel : Pending::forces;
}

void BlockStepIntegrator::advance(long steps) {
  if (steps <= 0) return;
  prepare();
  std::vector<std::uint32_t> indices;
  indices.reserve(p_.n);
  const std::uint64_t end = tick_ + static_cast<std::uint64_t>(steps) * ticks_per_step_;
  if (opening_pending_) {
    // Levels chosen at the last synchronisation may run past this end (only with long_levels).
    fit_levels_to(end);
    kick(all_, 0.5);
    opening_pending_ = false;
  }
  end_ = end;
  while (tick_ < end) {
    unsigned finest = 0;
    for (auto l : levels_) finest = std::max<unsigned>(finest, l);
    const std::uint64_t step = ticks_longest_ >> finest;
    const std::uint64_t next = (tick_ / step + 1) * step;
    leapfrog_.drift(p_, all_, static_cast<double>(next - tick_) * tick_dt_);
    tick_ = next;
    ++substeps_;
    // Active: the particles whose step the tick is a multiple of, those on the coarsest
    // such level or finer (one comparison per particle, not a 64-bit modulo).
    const unsigned aligned = aligned_level();
    indices.clear();
    for (std::uint32_t i = 0; i < p_.n; ++i)
      if (levels_[i] >= aligned) indices.push_back(i);
    const bool everyone = indices.size() == p_.n;
    if (!everyone) subset_.assign(*rt_, indices);
    const ActiveSet& active = everyone ? all_ : subset_;
    forces(active, reference_);
    kick(active, 0.5);  // close the step with the old levels
    if (tick_ == end && everyone) break;  // synchronised: the opening kicks wait for the next call
    choose_levels(active, indices, false);
    kick(active, 0.5);  // open the next step with the new levels
  }
  // At the end every particle is active (every step ends by it).
  end_ = 0;
  choose_levels(all_, {}, false);
  opening_pending_ = true;
  rt_->finish();
}

}  // namespace gcstream
