#include "potential/potential.h"

#include <cmath>

namespace gcstream::potential {

const char* symmetry_name(Symmetry s) {
  switch (s) {
    case Symmetry::axisymmetric: return "axisymmetric";
    case Symmetry::spherical: return "spherical";
    case Symmetry::none: break;
  }
  return "without declared symmetry";
}

double Potential::circular_speed(double R) const {
  const Vec3 a = acceleration({R, 0.0, 0.0});
  const double v2 = -R * a.x;
  return v2 > 0 ? std::sqrt(v2) : 0.0;
}

double SphericalPotential::eval_impl(const Vec3& x, Vec3* acc) const {
  const double r = norm(x);
  if (acc) {
    // -dPhi/dr * x / r; at the centre the force of a regular profile vanishes.
    *acc = r > 0 ? (-dphi_dr(r) / r) * x : Vec3{};
  }
  return phi_r(r);
}

CompositePotential::CompositePotential(std::vector<PotentialPtr> parts) : parts_(std::move(parts)) {}

std::string CompositePotential::name() const {
  std::string s;
  for (const auto& p : parts_) s += (s.empty() ? "" : " + ") + p->name();
  return s;
}

double CompositePotential::eval_impl(const Vec3& x, Vec3* acc) const {
  double phi = 0;
  if (acc) *acc = Vec3{};
  for (const auto& p : parts_) {
    Vec3 a;
    phi += p->eval(x, acc ? &a : nullptr);
    if (acc) *acc += a;
  }
  return phi;
}

Symmetry CompositePotential::symmetry() const {
  Symmetry s = Symmetry::spherical;
  for (const auto& p : parts_) s = weakest(s, p->symmetry());
  return s;
}

double CompositePotential::density_impl(const Vec3& x) const {
  double rho = 0;
  for (const auto& p : parts_) rho += p->density(x);
  return rho;
}

}  // namespace gcstream::potential
