#pragma once
#include <cstddef>
#include <memory>
#include <string>

#include "cl/runtime.h"
#include "sim/fmm_solver.h"
#include "sim/force_solver.h"
#include "sim/tree_config.h"

namespace gcstream {

// Which self-gravity solver a run uses: "direct", "tree", "fmm" (cell-cell
// interactions), or "auto" (the tree above tree_threshold particles, where it
// overtakes the O(N^2) direct kernel on PoCL).
enum class SolverKind { automatic, direct, tree, fmm };
constexpr std::size_t tree_threshold = 8192;

// Throws std::invalid_argument naming the allowed values.
SolverKind parse_solver_kind(const std::string& name);

std::unique_ptr<ForceSolver> make_force_solver(std::shared_ptr<cl::Runtime> rt, SolverKind kind, std::size_t n,
                                               const TreeConfig& tree = {}, const FmmConfig& fmm = {});

}  // namespace gcstream
