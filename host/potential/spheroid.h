#pragma once
#include "potential/galpot_params.h"

namespace gcstream::potential {

// A GalPot spheroid's density, rho0 (m/r0)^-gamma (1 + m/r0)^(gamma-beta) exp(-(m/r_cut)^2).
class SpheroidDensity {
 public:
  explicit SpheroidDensity(const SpheroidParams& params);
  double operator()(double R, double z) const;
  const SpheroidParams& params() const { return p_; }

 private:
  SpheroidParams p_;
};

}  // namespace gcstream::potential
