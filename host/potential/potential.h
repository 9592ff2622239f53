#pragma once
#include <memory>
#include <string>
#include <vector>

#include "potential/density.h"
#include "units.h"
#include "util/vec3.h"

namespace gcstream::potential {

// A static gravitational potential in double precision (AGAMA's BasePotential idea):
// immutable, shared by pointer, one public non-virtual evaluation contract that
// forwards to protected virtuals. It is also the Density of the matter that generates
// it (density(), symmetry()). Units: kpc, km/s, Msun; Phi in (km/s)^2, zero at
// infinity; accelerations in (km/s)^2/kpc.
class Potential : public Density {
 public:
  // Phi at x; where acc is not null it also receives the acceleration -grad Phi.
  double eval(const Vec3& x, Vec3* acc = nullptr) const { return eval_impl(x, acc); }
  double potential(const Vec3& x) const { return eval_impl(x, nullptr); }
  Vec3 acceleration(const Vec3& x) const {
    Vec3 a;
    eval_impl(x, &a);
    return a;
  }
  // Circular speed sqrt(R dPhi/dR) in the plane z = 0 at cylindrical radius R along x;
  // 0 where the radial force is repulsive.
  double circular_speed(double R) const;

 protected:
  virtual double eval_impl(const Vec3& x, Vec3* acc) const = 0;
};

using PotentialPtr = std::shared_ptr<const Potential>;

// A spherical potential defined by its radial profile: the analytic spheres implement
// these, and set-up code (Eddington inversion, Jeans dispersions) uses them directly.
class SphericalPotential : public Potential {
 public:
  virtual double phi_r(double r) const = 0;         // Phi(r)
  virtual double dphi_dr(double r) const = 0;       // dPhi/dr = G M(<r) / r^2
  virtual double density_r(double r) const = 0;     // rho(r)
  virtual double enclosed_mass(double r) const = 0;  // M(<r)
  Symmetry symmetry() const override { return Symmetry::spherical; }

 protected:
  double eval_impl(const Vec3& x, Vec3* acc) const override;
  double density_impl(const Vec3& x) const override { return density_r(norm(x)); }
};

using SphericalPtr = std::shared_ptr<const SphericalPotential>;

// The sum of several potentials (e.g. host galaxy + a point mass).
class CompositePotential final : public Potential {
 public:
  explicit CompositePotential(std::vector<PotentialPtr> parts);
  std::string name() const override;
  const std::vector<PotentialPtr>& parts() const { return parts_; }
  Symmetry symmetry() const override;  // the weakest of the parts'

 protected:
  double eval_impl(const Vec3& x, Vec3* acc) const override;
  double density_impl(const Vec3& x) const override;

 private:
  std::vector<PotentialPtr> parts_;
};

}  // namespace gcstream::potential
