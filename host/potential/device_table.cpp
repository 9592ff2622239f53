#include "potential/device_table.h"

#include <cmath>
#include <stdexcept>

namespace gcstream::potential {
namespace {

// (Phi, dPhi/du, dPhi/dtheta, d2Phi/du dtheta) at one node.
using NodeValues = std::array<double, 4>;

// The grid geometry and every node, from `at(r, theta)`.
template <class At>
FieldTable tabulate(const FieldTableGrid& grid, At at) {
  if (grid.n_u < 4 || grid.n_theta < 4 || !(grid.r_min > 0) || !(grid.r_max > grid.r_min))
    throw std::invalid_argument("field table needs >= 4 nodes per axis and 0 < r_min < r_max");
  FieldTable t;
  t.grid = grid;
  t.u0 = std::log(grid.r_min);
  t.du = std::log(grid.r_max / grid.r_min) / static_cast<double>(grid.n_u - 1);
  t.dtheta = 0.5 * M_PI / static_cast<double>(grid.n_theta - 1);
  t.nodes.resize(grid.n_u * grid.n_theta);
  for (std::size_t k = 0; k < grid.n_u; ++k) {
    const double r = std::exp(t.u0 + t.du * static_cast<double>(k));
    for (std::size_t j = 0; j < grid.n_theta; ++j) t.nodes[k * grid.n_theta + j] = at(r, t.dtheta * static_cast<double>(j));
  }
  return t;
}

// dPhi/du = r dPhi/dr and dPhi/dtheta at (r, theta) in the x-z plane, from the forces.
std::array<double, 3> polar_values(const Potential& p, double r, double theta) {
  const double s = std::sin(theta), c = std::cos(theta);
  Vec3 a;
  const double f = p.eval({r * s, 0.0, r * c}, &a);
  // grad Phi = -a; e_r = (s, 0, c), e_theta = (c, 0, -s).
  return {f, -r * (a.x * s + a.z * c), -r * (a.x * c - a.z * s)};
}

}  // namespace

FieldTable FieldTable::from_potential(const Potential& potential, const FieldTableGrid& grid) {
  if (const auto* galpot = dynamic_cast<const GalPot*>(&potential)) return from_galpot(*galpot, grid);
  return from_axisymmetric(potential, grid);
}

FieldTable FieldTable::from_galpot(const GalPot& galpot, const FieldTableGrid& grid) {
  const Multipole& mp = galpot.multipole();
  FieldTable t = tabulate(grid, [&](double r, double theta) -> NodeValues {
    const double x = std::cos(theta), sin_t = std::sin(theta);
    double dr = 0, dx = 0, drdx = 0;
    const double f = mp.eval_polar(r, x, &dr, &dx, &drdx);
    // d/du = r d/dr, d/dtheta = -sin(theta) d/dx.
    return {f, r * dr, -sin_t * dx, -sin_t * r * drdx};
  });
  t.G = galpot.G();
  t.disks = galpot.params().disks;
  t.phi_far = mp.eval_polar(grid.r_max, 0.0, nullptr, nullptr);
  return t;
}

FieldTable FieldTable::from_axisymmetric(const Potential& potential, const FieldTableGrid& grid) {
  if (potential.symmetry() == Symmetry::none)
    throw std::invalid_argument("device field table: " + potential.name() + " is " +
                                symmetry_name(potential.symmetry()) +
                                "; the table holds only fields axisymmetric about z and symmetric in z = 0");
  FieldTable t = tabulate(grid, [&](double r, double theta) -> NodeValues {
    const auto v = polar_values(potential, r, theta);
    // d/dtheta of dPhi/du, fourth order in h: truncation ~h^4, rounding ~1e-16 / h.
    const double h = 1e-3;
    auto f_u = [&](double th) { return polar_values(potential, r, th)[1]; };
    const double cross = (8 * (f_u(theta + h) - f_u(theta - h)) - (f_u(theta + 2 * h) - f_u(theta - 2 * h))) / (12 * h);
    return {v[0], v[1], v[2], cross};
  });
  t.phi_far = potential.potential({grid.r_max, 0.0, 0.0});
  return t;
}

}  // namespace gcstream::potential
