#pragma once
#include <cstddef>
#include <memory>
#include <string>

#include "cl/runtime.h"
#include "config/run_config.h"
#include "gravity/fmm_solver.h"
#include "gravity/force_solver.h"
#include "gravity/tree_config.h"

namespace gcstream {

// Which self-gravity solver a run uses: "direct", "tree", "fmm" (cell-cell
// interactions), or "auto".
enum class SolverKind { automatic, direct, tree, fmm };

// Throws std::invalid_argument naming the allowed values.
SolverKind parse_solver_kind(const std::string& name);
// Its inverse: "auto", "direct", "tree" or "fmm" (a solver's name()).
std::string solver_kind_name(SolverKind kind);

// The force-solver module's settings (section Gravity) and the one "auto" rule: the
// O(N^2) direct kernel up to direct_max_particles, the fmm above (the run, its
// diagnostics' unbinding and every other caller go through choose()).
struct ForceSolverSettings {
  SolverKind kind = SolverKind::automatic;
  // auto's solver above direct_max_particles. The diagnostics' unbinding keeps the tree
  // (the subhalo's bound mass as every earlier run measured it).
  SolverKind above_direct = SolverKind::fmm;
  TreeConfig tree;
  FmmConfig fmm;
  std::size_t direct_max_particles = 20000;  // the schema's default of Gravity:direct_max_particles

  // Gravity:solver, theta, fmm_theta, direct_max_particles.
  static ForceSolverSettings from_config(const config::RunConfig& cfg);
  // The solver for n particles (auto resolved).
  SolverKind choose(std::size_t n) const;
};

std::unique_ptr<ForceSolver> make_force_solver(std::shared_ptr<cl::Runtime> rt, const ForceSolverSettings& settings,
                                               std::size_t n);

}  // namespace gcstream
