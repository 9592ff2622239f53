#pragma once
#include "potential/galpot_params.h"

namespace gcstream::potential {

// One GalPot disk split as Dehnen & Binney (1998): an ansatz potential
// Phi_a = 4 pi G Sigma(r) H(z), with r the *spherical* radius and H'' = h, whose
// Laplacian differs from the true density only by a smooth residual that the
// multipole expansion then handles.
class DiskAnsatz {
 public:
  DiskAnsatz(const DiskParams& params, double G);

  // True density Sigma(R) h(z) (zero off-plane for a thin sheet).
  double density(double R, double z) const;
  // Laplacian of the ansatz over 4 pi G, without its delta-function part for a thin
  // sheet (that part cancels the sheet's own density).
  double ansatz_density(double R, double z) const;
  // The residual the multipole expansion must represent: density - ansatz_density.
  double residual_density(double R, double z) const;
  // Ansatz potential; where aR/az are not null, also -dPhi/dR and -dPhi/dz.
  double potential(double R, double z, double* aR, double* az) const;

  const DiskParams& params() const { return p_; }

 private:
  struct Surface { double s, ds, d2s; };  // Sigma and its r-derivatives
  struct Vertical { double h, H, dH; };   // h, H and H'
  // Laplacian of the ansatz over 4 pi G = sigma_r * h + rest (r spherical).
  struct Terms { double sigma_r, h, rest; };
  Terms terms(double R, double z) const;
  Surface surface(double r) const;
  Vertical vertical(double z) const;

  DiskParams p_;
  double four_pi_G_;
};

}  // namespace gcstream::potential
