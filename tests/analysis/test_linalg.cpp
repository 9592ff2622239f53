#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "analysis/linalg.h"
#include "analysis/linalg_clblast.h"
#include "support/test_runtime.h"

using namespace gcstream;
using namespace gcstream::analysis;

TEST_CASE("symmetric 3x3 eigenvectors and Cholesky solves", "[analysis]") {
  const Mat3 m{4, 1, 0.5, 1, 3, 0.2, 0.5, 0.2, 1};
  const auto e = symmetric_eigen(m);
  REQUIRE(e.values[0] <= e.values[1]);
  REQUIRE(e.values[1] <= e.values[2]);
  for (int k = 0; k < 3; ++k) {
    const Vec3 mv = analysis::apply(m, e.vectors[k]);
    CHECK(norm(mv - e.values[k] * e.vectors[k]) < 1e-12);
  }
  const auto c = solve_spd({4, 2, 2, 3}, {2, 1});  // exact: (0.5, 0)
  CHECK(c[0] == Approx(0.5).margin(1e-14));
  CHECK(c[1] == Approx(0.0).margin(1e-14));
  CHECK_THROWS_WITH(solve_spd({1, 1, 1, 1}, {1, 1}), Catch::Contains("degenerate"));
}

TEST_CASE("CLBlast and CPU paths agree to float rounding", "[analysis][clblast]") {
  auto rt = test::runtime();
  const ClblastLinalg device(rt->context(), rt->queue(), rt->info().fp64, 0);  // min_size 0: always the device
  const CpuLinalg cpu;
  // Relative agreement expected: double rounding on fp64 devices, float rounding otherwise.
  const double tol = device.double_precision() ? 1e-11 : 2e-5;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0, 1);
  std::vector<Vec3> n(20000);
  for (auto& u : n) {
    u = {g(rng), 0.1 * g(rng), g(rng)};
    u = (1 / norm(u)) * u;
  }
  const Mat3 a = cpu.moment_tensor(n), b = device.moment_tensor(n);
  for (int k = 0; k < 9; ++k) CHECK(b[k] == Approx(a[k]).epsilon(tol).margin(tol * n.size()));
  // The pole (smallest eigenvector) agrees to well below 0.1 deg.
  const Vec3 pa = symmetric_eigen(a).vectors[0], pb = symmetric_eigen(b).vectors[0];
  CHECK(std::fabs(dot(pa, pb)) > std::cos(1e-3 / 57.3));

  const Mat3 r{0.36, 0.48, -0.8, -0.8, 0.6, 0, 0.48, 0.64, 0.6};
  const auto ra = cpu.rotate(r, n), rb = device.rotate(r, n);
  double worst = 0;
  for (std::size_t i = 0; i < n.size(); ++i) worst = std::max(worst, norm(ra[i] - rb[i]));
  CHECK(worst < (device.double_precision() ? 1e-14 : 3e-7));

  std::vector<double> x(5000), y(5000), w(5000, 1.0);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = -1 + 2.0 * i / (x.size() - 1), y[i] = 0.3 - x[i] + 0.2 * x[i] * x[i] * x[i] + 0.01 * g(rng);
  for (std::size_t i = 0; i < x.size(); i += 7) w[i] = 0;  // clipped stars
  std::vector<double> aa, ab, ba, bb;
  cpu.normal_equations(x, y, w, 3, aa, ab);
  device.normal_equations(x, y, w, 3, ba, bb);
  for (std::size_t k = 0; k < aa.size(); ++k) CHECK(ba[k] == Approx(aa[k]).epsilon(tol).margin(tol * x.size()));
  for (std::size_t k = 0; k < ab.size(); ++k) CHECK(bb[k] == Approx(ab[k]).epsilon(tol).margin(tol * x.size()));
  const auto ca = solve_spd(aa, ab), cb = solve_spd(ba, bb);
  for (std::size_t k = 0; k < ca.size(); ++k) CHECK(cb[k] == Approx(ca[k]).margin(device.double_precision() ? 1e-10 : 1e-3));
  // Below min_size the device object uses the CPU loops.
  const ClblastLinalg thresholded(rt->context(), rt->queue(), rt->info().fp64, 1000000);
  CHECK(thresholded.moment_tensor(n) == a);
}

TEST_CASE("CLBlast results do not depend on what their output buffers held before (beta = 0)", "[analysis][clblast]") {
  // BLAS leaves an output unread at beta = 0; CLBlast reads it (0 * NaN = NaN), and a fresh buffer may
  // reuse freed memory. Free NaN-filled buffers of the outputs' sizes first, so that a fresh one likely
  // lands on NaNs (the CI failure of 2026-12-25: NaN normal equations).
  auto rt = test::runtime();
  const ClblastLinalg device(rt->context(), rt->queue(), rt->info().fp64, 0);
  const std::size_t bytes_per = device.double_precision() ? sizeof(double) : sizeof(float);
  std::vector<double> x(300), y(300), w(300, 1.0);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 0.01 * i, y[i] = 1 + x[i];
  std::vector<Vec3> n(300, Vec3{0.6, 0.0, 0.8});
  for (int round = 0; round < 20; ++round) {
    for (const std::size_t count : {std::size_t(4), std::size_t(16), std::size_t(9), 3 * n.size()}) {
      ::cl::Buffer poison(rt->context(), CL_MEM_READ_WRITE, bytes_per * count);
      if (device.double_precision())
        rt->queue().enqueueFillBuffer(poison, std::nan(""), 0, bytes_per * count);
      else
        rt->queue().enqueueFillBuffer(poison, std::nanf(""), 0, bytes_per * count);
      rt->queue().finish();
    }
    std::vector<double> a, b;
    device.normal_equations(x, y, w, 3, a, b);
    for (const double v : a) REQUIRE(std::isfinite(v));
    for (const double v : b) REQUIRE(std::isfinite(v));
    const Mat3 m = device.moment_tensor(n);
    for (int k = 0; k < 9; ++k) REQUIRE(std::isfinite(m[k]));
    for (const Vec3& r : device.rotate(Mat3{1, 0, 0, 0, 1, 0, 0, 0, 1}, n)) REQUIRE(std::isfinite(r.x + r.y + r.z));
  }
}
