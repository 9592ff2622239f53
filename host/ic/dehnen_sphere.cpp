#include "ic/dehnen_sphere.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "ic/softened_potential.h"
#include "potential/analytic.h"

namespace gcstream::ic {

ErgodicDF dehnen_df(const DehnenSphereParams& p) {
  auto sphere = std::make_shared<potential::Dehnen>(p.mass, p.r0, p.gamma);  // validates M0, r0, gamma
  auto rho = [sphere](double r) { return sphere->density_r(r); };
  auto mass = [sphere](double r) { return sphere->enclosed_mass(r); };
  potential::SphericalPtr pot = sphere;
  if (p.softened_df && p.softening > 0)
    pot = std::make_shared<SoftenedSphere>(rho, mass, p.r0, INFINITY, p.softening, units::G);
  return ErgodicDF(rho, {pot}, p.r0, mass);
}

SampledSystem sample_dehnen_sphere(const DehnenSphereParams& p, std::uint64_t seed, std::size_t n) {
  return sample_component(dehnen_df(p), "Dehnen sphere", p.mass, p.particle_mass, p.mass_fraction, p.softening, seed, n);
}

}  // namespace gcstream::ic
