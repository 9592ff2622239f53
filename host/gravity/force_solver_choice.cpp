#include "gravity/force_solver_choice.h"

#include <stdexcept>

#include "gravity/direct_solver.h"
#include "gravity/tree_solver.h"

namespace gcstream {

SolverKind parse_solver_kind(const std::string& name) {
  if (name == "auto") return SolverKind::automatic;
  if (name == "direct") return SolverKind::direct;
  if (name == "tree") return SolverKind::tree;
  if (name == "fmm") return SolverKind::fmm;
  throw std::invalid_argument("force solver must be auto, direct, tree or fmm, not '" + name + "'");
}

std::string solver_kind_name(SolverKind kind) {
  switch (kind) {
    case SolverKind::automatic: return "auto";
    case SolverKind::direct: return "direct";
    case SolverKind::tree: return "tree";
    case SolverKind::fmm: return "fmm";
  }
  return "auto";
}

ForceSolverSettings ForceSolverSettings::from_config(const config::RunConfig& cfg) {
  ForceSolverSettings s;
  s.kind = parse_solver_kind(cfg.string("Gravity", "solver"));
  s.tree.theta = cfg.real("Gravity", "theta");
  s.tree.opening = cfg.string("Gravity", "opening");
  s.tree.alpha = cfg.real("Gravity", "alpha");
  s.fmm.theta = cfg.real("Gravity", "fmm_theta");
  s.fmm.target_theta = cfg.real("Gravity", "fmm_target_theta");
  s.fmm.refit_max_fraction = cfg.real("Gravity", "fmm_refit_max_fraction");
  s.direct_max_particles = static_cast<std::size_t>(cfg.integer("Gravity", "direct_max_particles"));
  return s;
}

SolverKind ForceSolverSettings::choose(std::size_t n) const {
  if (kind != SolverKind::automatic) return kind;
  return n > direct_max_particles ? above_direct : SolverKind::direct;
}

std::unique_ptr<ForceSolver> make_force_solver(std::shared_ptr<cl::Runtime> rt, const ForceSolverSettings& settings,
                                               std::size_t n) {
  const SolverKind kind = settings.choose(n);
  if (kind == SolverKind::fmm) return std::make_unique<FmmSolver>(std::move(rt), settings.fmm);
  if (kind == SolverKind::tree) return std::make_unique<TreeSolver>(std::move(rt), settings.tree);
  return std::make_unique<DirectSolver>(std::move(rt));
}

}  // namespace gcstream
