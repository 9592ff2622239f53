#include "ic/softened_king.h"

#include <cmath>
#include <memory>

#include "ic/eddington.h"
#include "ic/softened_potential.h"

namespace gcstream::ic {

Particles sample_king_softened(const KingModel& model, std::uint64_t seed, std::size_t n) {
  const auto& p = model.params();
  if (!(p.softening > 0)) return sample(model, seed, n);
  auto rho = [&model](double r) { return model.rho(r); };
  auto mass = [&model](double r) { return model.mass_within(r); };
  auto pot = std::make_shared<SoftenedSphere>(rho, mass, model.king_radius(), p.r_t, p.softening, model.G());
  EddingtonGrid grid;
  grid.nodes = 3000;
  grid.r_min = 1e-4;  // in units of r_t
  grid.r_max = 1.0;
  const ErgodicDF df(rho, {pot}, p.r_t, mass, grid, p.r_t);
  SampleOptions o;
  o.n = n ? n : static_cast<std::size_t>(std::llround(p.mass / p.particle_mass));
  o.mass_fraction = 1.0;
  o.softening = p.softening;
  o.seed = seed;
  return sample_ergodic(df, o).particles;
}

}  // namespace gcstream::ic
