#include "potential/device_table.h"

#include <cmath>
#include <stdexcept>

namespace gcstream::potential {

FieldTable FieldTable::from_galpot(const GalPot& galpot, const FieldTableGrid& grid) {
  if (grid.n_u < 4 || grid.n_theta < 4 || !(grid.r_min > 0) || !(grid.r_max > grid.r_min))
    throw std::invalid_argument("field table needs >= 4 nodes per axis and 0 < r_min < r_max");
  FieldTable t;
  t.grid = grid;
  t.G = galpot.G();
  t.disks = galpot.params().disks;
  t.u0 = std::log(grid.r_min);
  t.du = std::log(grid.r_max / grid.r_min) / static_cast<double>(grid.n_u - 1);
  t.dtheta = 0.5 * M_PI / static_cast<double>(grid.n_theta - 1);
  t.nodes.resize(grid.n_u * grid.n_theta);
  const Multipole& mp = galpot.multipole();
  for (std::size_t k = 0; k < grid.n_u; ++k) {
    const double r = std::exp(t.u0 + t.du * static_cast<double>(k));
    for (std::size_t j = 0; j < grid.n_theta; ++j) {
      const double theta = t.dtheta * static_cast<double>(j);
      const double x = std::cos(theta), sin_t = std::sin(theta);
      double dr = 0, dx = 0, drdx = 0;
      const double f = mp.eval_polar(r, x, &dr, &dx, &drdx);
      // d/du = r d/dr, d/dtheta = -sin(theta) d/dx.
      t.nodes[k * grid.n_theta + j] = {f, r * dr, -sin_t * dx, -sin_t * r * drdx};
    }
  }
  t.phi_far = mp.eval_polar(grid.r_max, 0.0, nullptr, nullptr);
  return t;
}

}  // namespace gcstream::potential
