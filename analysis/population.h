#pragma once
// Population statistics (docs/physics.md#population, the paper's eq. 1): n streams with
// measurements x_i +- delta_i are modelled as draws from a Gaussian of mean <x> and
// intrinsic dispersion sigma_x, each blurred by its own measurement error:
//   ln L = sum_i [ -ln(sqrt(2 pi) s_i) - (x_i - <x>)^2 / (2 s_i^2) ],  s_i^2 = sigma_x^2 + delta_i^2.
//
// Priors: flat in <x>; for sigma_x > 0 either
//   flat      p(sigma_x) = 1, or
//   jeffreys  p(sigma_x) = sqrt(I(sigma_x)) = sigma_x sqrt(2 sum_i 1/s_i^4), the Jeffreys
//             prior of sigma_x at fixed <x> for these heteroscedastic errors: it is 1/sigma_x
//             when sigma_x >> delta_i (the textbook scale prior) but, unlike 1/sigma_x,
//             stays proper at sigma_x -> 0, where the likelihood is finite.
// Both are improper at large sigma_x; the posterior is proper for n >= 3 streams
// (after integrating over <x>, L falls as sigma_x^-(n-1)), hence the minimum of 3.
//
// The posterior is two-dimensional, so it is evaluated on an adaptive grid (the exact
// reference, posterior_grid) and explored by an ensemble sampler (population_sampler.h).
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace gcstream::analysis {

struct Measurements {
  std::vector<double> x;    // one value per stream
  std::vector<double> err;  // its uncertainty delta_i > 0
  std::size_t size() const { return x.size(); }
};

enum class DispersionPrior { flat, jeffreys };
const char* prior_name(DispersionPrior p);
DispersionPrior parse_dispersion_prior(const std::string& name);  // "flat" | "jeffreys"

// Throws std::invalid_argument when fewer than 3 streams, or a value or error is not finite,
// or an error is <= 0.
void check_measurements(const Measurements& m);

double eq1_log_likelihood(const Measurements& m, double mean, double dispersion);
// ln p(sigma_x) up to a constant; -inf for sigma_x <= 0.
double log_dispersion_prior(const Measurements& m, double dispersion, DispersionPrior prior);
double log_posterior(const Measurements& m, double mean, double dispersion, DispersionPrior prior);

struct Interval {
  double median = 0, p16 = 0, p84 = 0;
};
struct PosteriorSummary {
  Interval mean, dispersion;
};

// Quantile q of the sorted values (linear interpolation between order statistics).
double sample_quantile(const std::vector<double>& sorted, double q);
Interval sample_interval(std::vector<double> values);

struct GridOptions {
  std::size_t cells = 200;       // per axis of the final grid
  double log_threshold = 16.0;   // the grid spans where ln p > max - this (e^-16 ~ 1e-7)
  int max_refinements = 40;
  DispersionPrior prior = DispersionPrior::flat;
};

// The posterior on a regular grid of cells in (t, u), u = ln sigma_x and
// <x> = xbar + t sqrt(sigma_x^2 + mean delta^2): in these coordinates the posterior is
// compact even when it is not in (<x>, sigma_x) -- for 3 streams and the flat prior the
// marginals fall only as sigma_x^-2 and |<x>|^-2, but in u the tails are exponential and
// t's conditional width is ~1/sqrt(n) at every sigma_x; sigma_x -> 0 is u -> -infinity.
// The box is moved and resized until it holds every cell within log_threshold of the
// maximum and that region fills it. Marginal quantiles are exact for the piecewise-uniform
// cells: sigma_x's from the u-marginal, <x>'s from each cell's <x>-interval.
struct PosteriorGrid {
  double t_lo = 0, t_hi = 0, u_lo = 0, u_hi = 0;
  std::size_t cells = 0;
  std::vector<double> u_marginal;  // cell masses along u, summing to 1
  PosteriorSummary summary;
  int refinements = 0;
  double dispersion_lo() const { return std::exp(u_lo); }  // the grid's smallest sigma_x
};
PosteriorGrid posterior_grid(const Measurements& m, const GridOptions& options);

}  // namespace gcstream::analysis
