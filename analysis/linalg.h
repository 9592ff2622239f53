#pragma once
// The small dense linear algebra of the stream analysis: 3x3 rotations and moment
// tensors, symmetric 3x3 eigenvectors and polynomial normal equations. The heavy
// parts (over all particles) sit behind `Linalg` so that large inputs can run on an
// OpenCL device through CLBlast (linalg_clblast.h) and small ones stay on the CPU.
#include <array>
#include <cstddef>
#include <vector>

#include "util/vec3.h"

namespace gcstream::analysis {

using Mat3 = std::array<double, 9>;  // row-major

Vec3 apply(const Mat3& m, const Vec3& v);

// Eigen-decomposition of a symmetric 3x3 matrix by cyclic Jacobi rotations (exact to
// double rounding, no conditioning issues for nearly degenerate eigenvalues).
// values ascending; vectors[k] is the unit eigenvector of values[k].
struct SymmetricEigen {
  std::array<double, 3> values;
  std::array<Vec3, 3> vectors;
};
SymmetricEigen symmetric_eigen(const Mat3& m);

// Solves A c = b for a symmetric positive definite k x k matrix `a` (row-major) by
// Cholesky. Throws std::runtime_error when A is not positive definite (degenerate fit).
std::vector<double> solve_spd(std::vector<double> a, std::vector<double> b);

class Linalg {
 public:
  virtual ~Linalg() = default;
  virtual const char* name() const = 0;
  // sum_i n_i n_i^T
  virtual Mat3 moment_tensor(const std::vector<Vec3>& n) const = 0;
  // out_i = R v_i for every vector (the frame rotation of all particles).
  virtual std::vector<Vec3> rotate(const Mat3& r, const std::vector<Vec3>& v) const = 0;
  // Normal equations of the weighted least-squares polynomial fit y ~ sum_j c_j x^j,
  // j = 0..degree: a = V^T W V ((degree+1)^2, row-major), b = V^T W y, V_ij = x_i^j.
  virtual void normal_equations(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<double>& w, int degree, std::vector<double>& a,
                                std::vector<double>& b) const = 0;
};

// Plain loops in double precision.
class CpuLinalg final : public Linalg {
 public:
  const char* name() const override { return "cpu"; }
  Mat3 moment_tensor(const std::vector<Vec3>& n) const override;
  std::vector<Vec3> rotate(const Mat3& r, const std::vector<Vec3>& v) const override;
  void normal_equations(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& w,
                        int degree, std::vector<double>& a, std::vector<double>& b) const override;
};

const Linalg& cpu_linalg();

}  // namespace gcstream::analysis
