#include "potential/galpot.h"

#include <cmath>

#include "util/quadrature.h"

namespace gcstream::potential {
namespace {

// What the multipole expands: the spheroids plus each disk's density less its ansatz.
class GalPotResidual final : public Density {
 public:
  GalPotResidual(std::vector<DiskAnsatz> disks, std::vector<SpheroidDensity> spheroids)
      : disks_(std::move(disks)), spheroids_(std::move(spheroids)) {}
  std::string name() const override { return "GalPot residual density"; }
  Symmetry symmetry() const override { return Symmetry::axisymmetric; }

 protected:
  double density_impl(const Vec3& x) const override {
    const double R = std::hypot(x.x, x.y);
    double rho = 0;
    for (const auto& s : spheroids_) rho += s(R, x.z);
    for (const auto& d : disks_) rho += d.residual_density(R, x.z);
    return rho;
  }

 private:
  std::vector<DiskAnsatz> disks_;
  std::vector<SpheroidDensity> spheroids_;
};

}  // namespace

GalPot::GalPot(const GalPotParams& params, MultipoleGrid grid, double G) : params_(params), G_(G) {
  for (const auto& d : params_.disks) disks_.emplace_back(d, G);
  for (const auto& s : params_.spheroids) spheroids_.emplace_back(s);
  multipole_ = std::make_shared<Multipole>(std::make_shared<GalPotResidual>(disks_, spheroids_), grid, G,
                                           "GalPot residual multipole");
}

double GalPot::eval_impl(const Vec3& x, Vec3* acc) const {
  Vec3 a;
  double phi = multipole_->eval(x, acc ? &a : nullptr);
  const double R = std::hypot(x.x, x.y);
  double aR = 0, az = 0;
  for (const auto& d : disks_) {
    double dR = 0, dz = 0;
    phi += d.potential(R, x.z, acc ? &dR : nullptr, acc ? &dz : nullptr);
    aR += dR;
    az += dz;
  }
  if (acc) {
    const double cx = R > 0 ? x.x / R : 0.0, cy = R > 0 ? x.y / R : 0.0;
    *acc = a + Vec3{aR * cx, aR * cy, az};
  }
  return phi;
}

double GalPot::density_impl(const Vec3& x) const {
  const double R = std::hypot(x.x, x.y);
  double rho = 0;
  for (const auto& s : spheroids_) rho += s(R, x.z);
  for (const auto& d : disks_) rho += d.density(R, x.z);
  return rho;
}

double GalPot::surface_density(double R, double z_max) const {
  // Gauss-Legendre on [0, z_max] in pieces that resolve the thinnest disk; both sides.
  const GaussLegendre gl(16);
  const int pieces = 200;
  double sum = 0;
  for (int p = 0; p < pieces; ++p) {
    const double a = z_max * p / pieces, b = z_max * (p + 1) / pieces;
    for (std::size_t i = 0; i < gl.x.size(); ++i) {
      const double z = 0.5 * (a + b) + 0.5 * (b - a) * gl.x[i];
      sum += 0.5 * (b - a) * gl.w[i] * density({R, 0.0, z});
    }
  }
  double sheets = 0;
  for (const auto& d : disks_)
    if (d.params().z_d == 0) sheets += d.params().sigma0 * std::exp(-d.params().r_hole / R - R / d.params().r_d +
                                                                     d.params().eps * std::cos(R / d.params().r_d));
  return 2 * sum + sheets;
}

}  // namespace gcstream::potential
