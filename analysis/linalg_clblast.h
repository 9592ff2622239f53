#pragma once
// The device path of Linalg: the moment tensor (N^T N), the frame rotation of all
// particles (V R^T) and the polynomial normal equations (V^T W V, V^T W y) as CLBlast
// GEMM/GEMV calls on a given OpenCL context and queue. Double precision when the
// device has fp64, else float (results then agree with CpuLinalg to float rounding).
// Inputs with fewer than `min_size` rows go to the CPU path: below ~1e5 rows the
// transfers and launches cost more than the loops.
#include <cstddef>

#include "analysis/linalg.h"
#include "cl/opencl.h"

namespace gcstream::analysis {

class ClblastLinalg final : public Linalg {
 public:
  ClblastLinalg(::cl::Context context, ::cl::CommandQueue queue, bool fp64, std::size_t min_size = 100000);

  const char* name() const override { return fp64_ ? "clblast-double" : "clblast-float"; }
  bool double_precision() const { return fp64_; }
  std::size_t min_size() const { return min_size_; }

  Mat3 moment_tensor(const std::vector<Vec3>& n) const override;
  std::vector<Vec3> rotate(const Mat3& r, const std::vector<Vec3>& v) const override;
  void normal_equations(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& w,
                        int degree, std::vector<double>& a, std::vector<double>& b) const override;

 private:
  template <class T>
  Mat3 moment_tensor_as(const std::vector<Vec3>& n) const;
  template <class T>
  std::vector<Vec3> rotate_as(const Mat3& r, const std::vector<Vec3>& v) const;
  template <class T>
  void normal_equations_as(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& w,
                           int degree, std::vector<double>& a, std::vector<double>& b) const;

  ::cl::Context context_;
  mutable ::cl::CommandQueue queue_;
  bool fp64_;
  std::size_t min_size_;
};

}  // namespace gcstream::analysis
