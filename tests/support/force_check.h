#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "gravity/force_solver.h"
#include "util/particles.h"

namespace gcstream::test {

// How far a device force solver is from the double-precision host reference.
struct ForceErrors {
  double max_acc = 0, median_acc = 0, p99_acc = 0;  // |a - a_ref| / |a_ref|
  double max_pot = 0;                               // |Phi - Phi_ref| / |Phi_ref|
  std::string summary() const;
};

// Runs `solver` on `p` for `targets` (all when empty) and compares with direct_sum_reference.
// Particles with a zero reference acceleration (a lone particle) must get exactly zero.
ForceErrors compare_with_reference(ForceSolver& solver, const Particles& p, double G,
                                   const std::vector<std::uint32_t>& targets = {});

// Errors of device forces `got` (indexed by particle) on the `sample` particles (all
// when empty) against the double-precision host sum.
ForceErrors errors_on_sample(const std::vector<cl_double4>& got, const Particles& p, double G,
                             const std::vector<std::uint32_t>& sample);

// Device accelerations and potentials of all particles, read back; `rt` is the runtime
// the solver was made with (the shared test runtime in the first form).
std::vector<cl_double4> device_forces(ForceSolver& solver, const Particles& p, double G,
                                      const std::vector<std::uint32_t>& targets = {});
std::vector<cl_double4> device_forces(cl::Runtime& rt, ForceSolver& solver, const Particles& p, double G,
                                      const std::vector<std::uint32_t>& targets);

// The indices 0 .. n-1 (the GC's stars, which test bodies put first; everyone).
std::vector<std::uint32_t> first_n(std::size_t n);

// Entries of a and b (all, or those listed in among) that differ in any bit.
std::size_t bitwise_differences(const std::vector<cl_double4>& a, const std::vector<cl_double4>& b,
                                const std::vector<std::uint32_t>& among = {});

// N particles in a clumpy, mixed-species configuration: random masses (1-1000),
// softening 2 pc or 20 pc, positions from a few overlapping Plummer-like clumps.
Particles mixed_particles(std::size_t n, std::uint64_t seed);

}  // namespace gcstream::test
