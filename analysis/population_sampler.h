#pragma once
// The eq. 1 posterior (population.h) explored by the affine-invariant ensemble sampler
// of Goodman & Weare (2010), the "stretch move" of emcee: walker k moves to
// Y = X_j + z (X_k - X_j) towards/away from a random other walker j, z ~ g(z) ∝ 1/sqrt(z)
// on [1/a, a], accepted with probability min(1, z^(d-1) p(Y) / p(X_k)).
//
// The walkers move in (<x>, ln sigma_x) with the Jacobian sigma_x in the target, so no
// walker can stick at the sigma_x = 0 boundary when the scatter is all measurement error.
// The integrated autocorrelation time tau follows emcee (walker-averaged autocorrelation,
// Sokal's automatic window M >= 5 tau; on every k-th step of chains longer than 5000 steps);
// a chain shorter than 50 tau is flagged.
//
// The walkers start in a small ball at the posterior's own scale: the grid's estimate
// (posterior_grid) of <x> and sigma_x, spread by a tenth of its 16-84 half-widths. Moments
// would fail where the grid does not: identical values give a sample variance of 0, so
// every walker would start at sigma_x = 0 with one <x>, and none could ever move.
// A chain whose acceptance after burn-in is below min_acceptance did not explore the
// posterior: an error, not a result.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "analysis/population.h"

namespace gcstream::analysis {

struct SamplerOptions {
  std::size_t walkers = 32;
  std::size_t steps = 3000;  // per walker, burn-in included
  std::size_t burn = 0;      // 0: steps / 4
  std::size_t max_samples = 2000;  // thinned samples kept for output (the summary uses all)
  double stretch = 2.0;            // a
  std::uint64_t seed = 1;
  DispersionPrior prior = DispersionPrior::flat;
  double min_acceptance = 0.05;  // below: std::runtime_error
};

struct SamplerResult {
  PosteriorSummary summary;
  std::vector<double> mean_samples, dispersion_samples;  // thinned, after burn-in
  double acceptance = 0;                  // fraction of accepted moves after burn-in
  double tau_mean = 0, tau_dispersion = 0;  // integrated autocorrelation times [steps]
  std::size_t steps_kept = 0;             // per walker, after burn-in
  double effective_samples = 0;           // walkers * steps_kept / max tau
  bool long_enough = false;               // steps_kept >= 50 max tau
};

// Starts at `start`, the grid's summary of the same posterior (a parameter whose interval
// has no width starts at the data's scale instead: the values' mean, the rms error).
SamplerResult sample_posterior(const Measurements& m, const SamplerOptions& options, const PosteriorSummary& start);
// Starts at the estimate of a coarse posterior_grid of the same prior.
SamplerResult sample_posterior(const Measurements& m, const SamplerOptions& options);

// chains[w][t]: one parameter of walker w at step t.
double integrated_autocorrelation_time(const std::vector<std::vector<double>>& chains, double window_c = 5.0);

}  // namespace gcstream::analysis
