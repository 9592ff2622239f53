// The device field table from any axisymmetric potential (not only GalPot), its refusal
// of one that is not, and the step limit that an external field owns.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <limits>

#include "util/rng.h"
#include "potential/analytic.h"
#include "potential/device_table.h"
#include "potential/galpot.h"
#include "integrate/block_step.h"
#include "gravity/direct_solver.h"
#include "external/host_field.h"
#include "support/test_runtime.h"

using namespace gcstream;
namespace gcl = gcstream::cl;

namespace {

// A Plummer sphere moved off the origin along x: a valid potential with no symmetry
// about the z axis.
class OffsetPlummer final : public potential::Potential {
 public:
  std::string name() const override { return "offset Plummer"; }

 protected:
  double eval_impl(const Vec3& x, Vec3* acc) const override { return sphere_.eval(x - Vec3{2, 0, 0}, acc); }
  double density_impl(const Vec3& x) const override { return sphere_.density(x - Vec3{2, 0, 0}); }

 private:
  potential::Plummer sphere_{1e10, 1.0};
};

// Points log-uniform in r from 0.1 to r_max kpc, isotropic, a tenth within 0.3 kpc of the plane.
Particles sample_points(std::size_t n, double r_max = 200) {
  Particles p;
  Rng rng(41);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = 0.1 * std::pow(r_max / 0.1, rng.uniform());
    const double cz = i % 10 == 0 ? (0.3 / r) * (2 * rng.uniform() - 1) : 2 * rng.uniform() - 1;
    const double sz = std::sqrt(std::max(0.0, 1 - cz * cz)), ph = 2 * M_PI * rng.uniform();
    p.push_back({r * sz * std::cos(ph), r * sz * std::sin(ph), r * cz}, {0, 150, 20}, 1.0, 0.01);
  }
  return p;
}

// Worst relative errors of the device field built from `pot` against pot's own Phi and forces.
std::pair<double, double> table_errors(const potential::Potential& pot, double r_max = 200) {
  auto rt = test::runtime();
  DeviceHostField field(rt, potential::FieldTable::from_potential(pot));
  const std::size_t n = 5000;
  const Particles p = sample_points(n, r_max);
  DeviceParticles dp(*rt, p);
  gcl::DeviceArray<cl_double4> ext(*rt, n, "ext");
  field.evaluate(dp, ActiveSet::everyone(*rt, n), ext);
  const auto got = ext.read(*rt);
  double worst_acc = 0, worst_phi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 a;
    const double phi = pot.eval(p.pos[i], &a);
    const double e = norm(Vec3{got[i].s[0], got[i].s[1], got[i].s[2]} - a) / norm(a);
    worst_acc = std::max(worst_acc, e);
    worst_phi = std::max(worst_phi, std::fabs(got[i].s[3] / phi - 1));
  }
  std::printf("device field table of %s, %zu points 0.1-%g kpc: max rel err |a| %.2e, Phi %.2e\n", pot.name().c_str(),
              n, r_max, worst_acc, worst_phi);
  return {worst_acc, worst_phi};
}

}  // namespace

TEST_CASE("the device field table of an analytic axisymmetric potential matches the potential's own forces",
          "[sim][host_field][field_table]") {
  // A thick Miyamoto-Nagai disc (a flattened bulge): the whole field is tabulated, no
  // GalPot disks.
  const potential::MiyamotoNagai thick(6.8e10, 3.0, 3.0);
  const auto [acc, phi] = table_errors(thick);
  CHECK(acc < 2e-4);
  CHECK(phi < 1e-6);
  // A spherical potential is axisymmetric too; a sum keeps its parts' symmetry.
  const potential::Dehnen sphere(1e12, 20.0, 1.0);
  const auto [acc_s, phi_s] = table_errors(sphere);
  CHECK(acc_s < 1e-6);
  CHECK(phi_s < 1e-8);
  const potential::CompositePotential both({std::make_shared<potential::MiyamotoNagai>(thick),
                                            std::make_shared<potential::Dehnen>(sphere)});
  CHECK(table_errors(both).first < 2e-4);
  // The table resolves angles above its ~1 degree node spacing: the thinner a disc, the
  // worse (within 30 kpc). That is why GalPot's thin disks are kept in closed form.
  double previous = 0;
  for (double b : {3.0, 1.0, 0.28}) {
    const double err = table_errors(potential::MiyamotoNagai(6.8e10, 3.0, b), 30).first;
    CHECK(err > previous);
    previous = err;
  }
  CHECK(previous < 3e-3);
}

TEST_CASE("a table from any potential's forces has the nodes of the exact multipole derivatives", "[sim][field_table]") {
  // GalPot's residual multipole is a Potential too: tabulated through the generic path
  // (forces, cross derivative by differences) it must give the nodes that
  // from_galpot takes from the multipole's own derivatives.
  const potential::GalPot mw(potential::db98_model1());
  potential::FieldTableGrid grid;
  grid.n_u = 61;
  grid.n_theta = 13;
  const auto exact = potential::FieldTable::from_galpot(mw, grid);
  const auto generic = potential::FieldTable::from_axisymmetric(mw.multipole(), grid);
  REQUIRE(exact.nodes.size() == generic.nodes.size());
  CHECK(generic.disks.empty());
  double scale[4] = {0, 0, 0, 0}, worst[4] = {0, 0, 0, 0};
  for (const auto& n : exact.nodes)
    for (int c = 0; c < 4; ++c) scale[c] = std::max(scale[c], std::fabs(n[c]));
  for (std::size_t i = 0; i < exact.nodes.size(); ++i)
    for (int c = 0; c < 4; ++c) worst[c] = std::max(worst[c], std::fabs(generic.nodes[i][c] - exact.nodes[i][c]) / scale[c]);
  std::printf("generic vs exact multipole nodes, worst difference over the largest value: Phi %.1e, Phi_u %.1e, "
              "Phi_theta %.1e, Phi_u_theta %.1e\n", worst[0], worst[1], worst[2], worst[3]);
  CHECK(worst[0] < 1e-14);
  CHECK(worst[1] < 1e-12);
  CHECK(worst[2] < 1e-12);
  CHECK(worst[3] < 1e-8);
  CHECK(generic.phi_far == Approx(exact.phi_far).epsilon(1e-12));
}

TEST_CASE("the device field table refuses a potential that is not axisymmetric", "[sim][host_field][field_table]") {
  const OffsetPlummer offset;
  CHECK_THROWS_WITH(potential::FieldTable::from_potential(offset),
                    Catch::Contains("device field table: offset Plummer is without declared symmetry") &&
                        Catch::Contains("axisymmetric about z and symmetric in z = 0"));
  // One part without symmetry makes the whole sum so.
  const potential::CompositePotential sum({std::make_shared<potential::Plummer>(1e10, 1.0),
                                           std::make_shared<OffsetPlummer>()});
  CHECK_THROWS_WITH(potential::FieldTable::from_potential(sum), Catch::Contains("without declared symmetry"));
}

TEST_CASE("the host field's step limit is eta sqrt(r/|a|) and eta r/|v| about its centre",
          "[sim][host_field][block_step]") {
  auto rt = test::runtime();
  const potential::MiyamotoNagai disc(6.8e10, 3.0, 0.28);
  DeviceHostField field(rt, potential::FieldTable::from_potential(disc));
  Particles p = sample_points(300);
  p.vel[7] = {};  // at rest: only the acceleration term
  DeviceParticles dp(*rt, p);
  const auto all = ActiveSet::everyone(*rt, p.size());
  gcl::DeviceArray<cl_double4> ext(*rt, p.size(), "ext");
  gcl::DeviceArray<cl_double> dt(*rt, p.size(), "dt");
  field.evaluate(dp, all, ext);
  const double eta = 0.2;
  field.timestep_limits(dp, all, ext, eta, dt);
  const auto a = ext.read(*rt);
  const auto got = dt.read(*rt);
  double worst = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = norm(p.pos[i]), amag = norm(Vec3{a[i].s[0], a[i].s[1], a[i].s[2]}), v = norm(p.vel[i]);
    double expect = eta * std::sqrt(r / amag);
    if (v > 0) expect = std::min(expect, eta * r / v);
    worst = std::max(worst, std::fabs(got[i] / expect - 1));
  }
  CHECK(worst < 1e-14);

  // Another centre: distances are measured from it.
  CentredFieldTimestep shifted(rt, Vec3{5, -3, 1});
  gcl::DeviceArray<cl_double> dt2(*rt, 2, "dt2");
  shifted.limits(dp, ActiveSet::subset(*rt, {3, 7}), ext, eta, dt2);
  const auto got2 = dt2.read(*rt);
  const double r7 = norm(p.pos[7] - Vec3{5, -3, 1});
  CHECK(got2[1] == Approx(eta * std::sqrt(r7 / norm(Vec3{a[7].s[0], a[7].s[1], a[7].s[2]}))).epsilon(1e-14));
  const double r3 = norm(p.pos[3] - Vec3{5, -3, 1});
  CHECK(got2[0] <= eta * r3 / norm(p.vel[3]) * (1 + 1e-14));
}

namespace {

// A field with no pull that asks for steps of dt_max / 16 everywhere: what the
// integrator does must come from the field's limit alone.
class FixedLimitField final : public ExternalField {
 public:
  FixedLimitField(std::shared_ptr<gcl::Runtime> rt, double dt) : rt_(std::move(rt)), dt_(dt) {}
  std::string name() const override { return "fixed step limit"; }
  void evaluate(const DeviceParticles&, const ActiveSet& active, gcl::DeviceArray<cl_double4>& ext) override {
    if (active.all) ext.write(*rt_, std::vector<cl_double4>(active.count, cl_double4{{0, 0, 0, 0}}));
  }
  void timestep_limits(const DeviceParticles&, const ActiveSet& active, const gcl::DeviceArray<cl_double4>&, double,
                       gcl::DeviceArray<cl_double>& dt_limit) override {
    dt_limit.write(*rt_, std::vector<cl_double>(active.count, dt_));
  }

 private:
  std::shared_ptr<gcl::Runtime> rt_;
  double dt_;
};

}  // namespace

TEST_CASE("block steps take the external field's own step limit", "[sim][block_step]") {
  auto rt = test::runtime();
  Particles p;
  p.push_back({10, 0, 0}, {0, 100, 0}, 1.0, 0.01);  // alone: no self-gravity limit
  DirectSolver solver(rt);
  for (bool use_limit : {true, false}) {
    DeviceParticles dp(*rt, p);
    BlockStepConfig cfg;
    cfg.dt_max = 1.0;
    cfg.max_level = 6;
    cfg.host_orbit_criterion = use_limit;
    FixedLimitField field(rt, cfg.dt_max / 16);
    BlockStepIntegrator integ(rt, solver, dp, units::G, cfg, &field);
    integ.prepare();
    CHECK(integ.levels()[0] == (use_limit ? 4 : 0));
  }
}
