#pragma once
// Which population does an observed stream come from? For population k with, per
// statistic j, mean mu_kj and intrinsic dispersion s_kj (eq. 1), and a measurement
// x_j +- e_j, the likelihood is the population's Gaussian convolved with the error,
//   L_k = prod_j N(x_j; mu_kj, sqrt(s_kj^2 + e_j^2)),
// averaged over the population's posterior samples of (mu_kj, s_kj) where it has them
// (the statistics are fitted independently, so the average factorises per statistic).
// P(k | x) = prior_k L_k / sum_l prior_l L_l over the populations used.
//
// Probabilities always sum to 1, even for a stream that none of the populations could
// have produced; such a stream is flagged instead: for each population the predictive
// tail probability P(chi^2 >= chi^2_obs) with chi^2 = sum_j (x_j - mu_kj)^2/(s_kj^2 + e_j^2)
// (chi^2 with as many degrees of freedom as statistics used, averaged over samples), and
// "far from every population" when all of them are below a threshold (default 1e-3).
#include <map>
#include <string>
#include <vector>

namespace gcstream::analysis {

// The three statistics of docs/physics.md#dispersions, by their results-table names.
const std::vector<std::string>& population_statistics();  // w_pc, sigma_lz, sigma_vlos

struct PopulationStatistic {
  double mean = 0, dispersion = 0;                  // medians (used when no samples)
  std::vector<double> mean_samples, dispersion_samples;  // posterior samples, paired by index
};

// kind: "in_situ", "cored", "cuspy" or "" (none of those): the sums reported.
struct Population {
  std::string name, kind;
  std::map<std::string, PopulationStatistic> statistics;  // keyed by statistic name
};
std::string population_kind(const std::string& group_name);  // SCu/LCu -> cuspy, SCo/LCo -> cored, in_situ...

// Throws std::invalid_argument naming the population and statistic when a mean is not
// finite or a sigma_x (median or sample) is not a finite number > 0: a population of zero
// variance is a failed fit (every stream but one at its mean would be impossible), not a
// population to compare with.
void check_population(const Population& p);

struct Measurement {
  double value = 0, err = 0;  // err 0: exact
};
struct Observation {
  std::string name;
  std::map<std::string, Measurement> values;  // keyed by statistic name; any subset
};

struct ClassifyOptions {
  std::map<std::string, double> kind_prior;  // by kind; default 1 each, split evenly within a kind
  double far_p = 1e-3;
};

struct Classification {
  std::vector<std::string> statistics_used;
  std::vector<double> log_likelihood, probability, tail_probability;  // per population
  std::map<std::string, double> kind_probability;  // in_situ, cored, cuspy (0 when none)
  bool far_from_all = false;
  std::size_t best = 0;  // index of the most probable population
};

// Throws for a population check_population refuses, or an observation without a usable statistic.
Classification classify(const Observation& obs, const std::vector<Population>& pops, const ClassifyOptions& o);

}  // namespace gcstream::analysis
