#include "integrate/force_evaluation.h"

#include <vector>

namespace gcstream {

ForceEvaluation::ForceEvaluation(cl::Runtime& rt, ForceSolver& solver, DeviceParticles& particles, double G,
                                 ExternalField* external)
    : solver_(solver),
      p_(particles),
      G_(G),
      external_(external),
      acc_pot_(rt, particles.n, "accelerations and potentials"),
      ext_(rt, particles.n, "external-field accelerations") {
  ext_.write(rt, std::vector<cl_double4>(particles.n, cl_double4{{0, 0, 0, 0}}));
}

void ForceEvaluation::compute(const ActiveSet& active, const Vec3& reference) {
  solver_.compute(p_, active, reference, G_, acc_pot_);
  if (external_) external_->evaluate(p_, active, ext_);
  evaluations_ += active.count;
}

}  // namespace gcstream
