#include "integrate/force_evaluation.h"

#include <chrono>
#include <vector>

namespace gcstream {

ForceEvaluation::ForceEvaluation(cl::Runtime& rt, ForceSolver& solver, DeviceParticles& particles, double G,
                                 ExternalField* external)
    : rt_(rt),
      solver_(solver),
      p_(particles),
      G_(G),
      external_(external),
      acc_pot_(rt, particles.n, "accelerations and potentials"),
      ext_(rt, particles.n, "external-field accelerations") {
  ext_.write(rt, std::vector<cl_double4>(particles.n, cl_double4{{0, 0, 0, 0}}));
}

void ForceEvaluation::compute(const ActiveSet& active, const Vec3& reference) {
  // Waiting for the device at each boundary costs microseconds against milliseconds of
  // work, and the integrator reads its levels back after every substep anyway.
  using clock = std::chrono::steady_clock;
  const auto seconds = [](clock::time_point a, clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
  rt_.finish();
  const auto t0 = clock::now();
  solver_.compute(p_, active, reference, G_, acc_pot_);
  rt_.finish();
  const auto t1 = clock::now();
  (active.all ? times_.full : times_.subsets) += seconds(t0, t1);
  ++(active.all ? times_.full_calls : times_.subset_calls);
  if (external_) {
    external_->evaluate(p_, active, ext_);
    rt_.finish();
    times_.external += seconds(t1, clock::now());
  }
  evaluations_ += active.count;
}

}  // namespace gcstream
