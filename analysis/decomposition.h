#pragma once
// The transverse profile split into a narrow component and a broad cocoon (the
// paper's Fig. 7 finding: in-situ streams are unimodal, accreted ones a narrow peak on
// a broad base). Unbinned maximum likelihood of the transverse offsets x_i (pc) under
//   one Gaussian     N(x | mu, s)                                      (2 parameters)
//   two Gaussians    (1 - f) N(x | mu, s_narrow) + f N(x | mu, s_cocoon) (4 parameters)
// with a common centre mu (both components follow the same orbit), fitted by
// expectation-conditional-maximisation from several starting fractions. The two-
// component model is reported when it wins by the Bayesian information criterion,
// Delta BIC = 2 (ln L_2 - ln L_1) - 2 ln n > bic_margin, and the cocoon is at least
// min_width_ratio times wider than the narrow part; otherwise the profile counts as
// one component (a Gaussian stream with slightly non-Gaussian tails, or a stack of
// segments of a little different widths, is not a cocoon).
// For each component the velocity dispersions are membership-weighted, with r_ik the
// posterior probability that star i belongs to component k: the weighted second
// moments sum_i r_ik v_i^2 = sum_j (sum_i r_ik r_ij) sigma_j^2 are solved for the
// sigma_j (the plain weighted dispersions would mix the components where they
// overlap); unbiased when a star's velocity does not depend on its transverse offset
// within a component. Velocities are taken about their common mean.
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace gcstream::analysis {

struct DecompositionOptions {
  std::size_t min_stars = 200;  // fewer: no fit (n_components = 0)
  // More stars than this (a DM profile, species all): the fit uses every k-th star,
  // k = ceil(n / max_stars); the statistical errors at 20000 stars are ~1%.
  std::size_t max_stars = 20000;
  double bic_margin = 10;       // "very strong" evidence on the usual BIC scale
  double min_width_ratio = 3;   // s_cocoon / s_narrow below this: one component
  int max_iterations = 300;  // a real cocoon converges in < 100; a Gaussian split in two creeps
};

struct ProfileComponent {
  double width = std::numeric_limits<double>::quiet_NaN();  // Gaussian sigma, in the units of x (pc)
  double fraction = 0;
  double sigma_lz = std::numeric_limits<double>::quiet_NaN();
  double sigma_vlos = std::numeric_limits<double>::quiet_NaN();
};

struct Decomposition {
  std::size_t n = 0;       // stars offered
  std::size_t n_used = 0;  // stars fitted (n, or the strided subsample)
  int n_components = 0;  // 0: too few stars; 1; 2
  double centre = std::numeric_limits<double>::quiet_NaN();
  ProfileComponent narrow;  // with one component: the single Gaussian, fraction 1
  ProfileComponent cocoon;  // with one component: width NaN, fraction 0
  double ln_l_single = std::numeric_limits<double>::quiet_NaN();
  double ln_l_double = std::numeric_limits<double>::quiet_NaN();
  double delta_bic = std::numeric_limits<double>::quiet_NaN();  // > 0 favours two components
  // The two-Gaussian fit as found, whether or not it was chosen.
  double fit_narrow_width = std::numeric_limits<double>::quiet_NaN();
  double fit_cocoon_width = std::numeric_limits<double>::quiet_NaN();
  double fit_cocoon_fraction = std::numeric_limits<double>::quiet_NaN();
  bool valid() const { return n_components > 0; }
};

// x: transverse offsets (pc); lz, vlos: the same stars' residuals about their smooth
// trends (same size as x, or empty for no velocity dispersions).
Decomposition decompose_profile(const std::vector<double>& x, const std::vector<double>& lz,
                                const std::vector<double>& vlos, const DecompositionOptions& options = {});

}  // namespace gcstream::analysis
