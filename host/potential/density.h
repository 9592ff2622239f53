#pragma once
#include <memory>
#include <string>

#include "util/vec3.h"

namespace gcstream::potential {

// What a density (and so a potential) is invariant under; expansions and the device
// field table accept only the symmetries they represent.
enum class Symmetry {
  none,          // no assumption
  axisymmetric,  // about the z axis, and mirror-symmetric in z = 0 (AGAMA's ST_AXISYMMETRIC)
  spherical,
};
// The weaker of two symmetries (what a sum of the two keeps).
inline Symmetry weakest(Symmetry a, Symmetry b) { return a < b ? a : b; }
// "axisymmetric" and so on, for messages.
const char* symmetry_name(Symmetry s);

// A mass distribution (AGAMA's BaseDensity): immutable, shared by pointer, one public
// non-virtual contract over protected virtuals. Potentials are densities too (the matter
// that generates them), and expansions are built from any Density. Units: kpc, Msun.
class Density {
 public:
  virtual ~Density() = default;

  virtual std::string name() const = 0;
  // Mass density at x (Msun/kpc^3).
  double density(const Vec3& x) const { return density_impl(x); }
  // Declared symmetry; `none` unless the model says otherwise.
  virtual Symmetry symmetry() const { return Symmetry::none; }

 protected:
  virtual double density_impl(const Vec3& x) const = 0;
};

using DensityPtr = std::shared_ptr<const Density>;

}  // namespace gcstream::potential
