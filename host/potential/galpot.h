#pragma once
#include <memory>
#include <vector>

#include "potential/disk_ansatz.h"
#include "potential/galpot_params.h"
#include "potential/multipole.h"
#include "potential/spheroid.h"

namespace gcstream::potential {

// A GalPot model (Dehnen & Binney 1998): disks as closed-form ansatz potentials plus a
// multipole expansion of everything else (spheroids and the disks' smooth residuals),
// solved once at construction. Potential zero at infinity.
class GalPot final : public Potential {
 public:
  explicit GalPot(const GalPotParams& params, MultipoleGrid grid = {}, double G = units::G);

  std::string name() const override { return "GalPot(" + params_.source + ")"; }
  const GalPotParams& params() const { return params_; }
  const std::vector<DiskAnsatz>& disks() const { return disks_; }
  const Multipole& multipole() const { return *multipole_; }
  double G() const { return G_; }
  Symmetry symmetry() const override { return Symmetry::axisymmetric; }

  // Surface density integrated over |z| < z_max at cylindrical radius R (Msun/kpc^2).
  double surface_density(double R, double z_max) const;

 protected:
  double eval_impl(const Vec3& x, Vec3* acc) const override;
  double density_impl(const Vec3& x) const override;

 private:
  GalPotParams params_;
  double G_;
  std::vector<DiskAnsatz> disks_;
  std::vector<SpheroidDensity> spheroids_;
  std::shared_ptr<const Multipole> multipole_;
};

}  // namespace gcstream::potential
