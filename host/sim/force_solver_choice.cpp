#include "sim/force_solver_choice.h"

#include <stdexcept>

#include "sim/direct_solver.h"
#include "sim/tree_solver.h"

namespace gcstream {

SolverKind parse_solver_kind(const std::string& name) {
  if (name == "auto") return SolverKind::automatic;
  if (name == "direct") return SolverKind::direct;
  if (name == "tree") return SolverKind::tree;
  if (name == "fmm") return SolverKind::fmm;
  throw std::invalid_argument("force solver must be auto, direct, tree or fmm, not '" + name + "'");
}

std::unique_ptr<ForceSolver> make_force_solver(std::shared_ptr<cl::Runtime> rt, SolverKind kind, std::size_t n,
                                               const TreeConfig& tree, const FmmConfig& fmm) {
  if (kind == SolverKind::automatic) kind = n > tree_threshold ? SolverKind::tree : SolverKind::direct;
  if (kind == SolverKind::fmm) return std::make_unique<FmmSolver>(std::move(rt), fmm);
  if (kind == SolverKind::tree) return std::make_unique<TreeSolver>(std::move(rt), tree);
  return std::make_unique<DirectSolver>(std::move(rt));
}

}  // namespace gcstream
