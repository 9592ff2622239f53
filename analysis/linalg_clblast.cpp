#include "analysis/linalg_clblast.h"

#include <clblast.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace gcstream::analysis {
namespace {

void check(clblast::StatusCode status, const char* what) {
  if (status != clblast::StatusCode::kSuccess)
    throw std::runtime_error(std::string("CLBlast ") + what + " failed with status " +
                             std::to_string(static_cast<int>(status)));
}

template <class T>
::cl::Buffer upload(const ::cl::Context& context, ::cl::CommandQueue& queue, const std::vector<T>& host) {
  ::cl::Buffer buffer(context, CL_MEM_READ_WRITE, sizeof(T) * std::max<std::size_t>(host.size(), 1));
  if (!host.empty()) queue.enqueueWriteBuffer(buffer, CL_TRUE, 0, sizeof(T) * host.size(), host.data());
  return buffer;
}

// CLBlast reads its output even at beta = 0 (0 * NaN = NaN), so an output starts as zeros, never as
// whatever a fresh allocation holds.
template <class T>
::cl::Buffer zeroed(const ::cl::Context& context, ::cl::CommandQueue& queue, std::size_t n) {
  ::cl::Buffer buffer(context, CL_MEM_READ_WRITE, sizeof(T) * n);
  queue.enqueueFillBuffer(buffer, T(0), 0, sizeof(T) * n);
  return buffer;
}

template <class T>
std::vector<T> download(::cl::CommandQueue& queue, const ::cl::Buffer& buffer, std::size_t n) {
  std::vector<T> host(n);
  queue.enqueueReadBuffer(buffer, CL_TRUE, 0, sizeof(T) * n, host.data());
  return host;
}

template <class T>
std::vector<T> flatten(const std::vector<Vec3>& v) {
  std::vector<T> out(3 * v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    out[3 * i] = static_cast<T>(v[i].x), out[3 * i + 1] = static_cast<T>(v[i].y), out[3 * i + 2] = static_cast<T>(v[i].z);
  return out;
}

}  // namespace

ClblastLinalg::ClblastLinalg(::cl::Context context, ::cl::CommandQueue queue, bool fp64, std::size_t min_size)
    : context_(std::move(context)), queue_(std::move(queue)), fp64_(fp64), min_size_(min_size) {}

template <class T>
Mat3 ClblastLinalg::moment_tensor_as(const std::vector<Vec3>& n) const {
  const auto a = upload(context_, queue_, flatten<T>(n));
  const auto c = zeroed<T>(context_, queue_, 9);
  cl_command_queue q = queue_();
  // C (3x3) = N^T N with N the n x 3 row-major matrix of unit vectors.
  check(clblast::Gemm<T>(clblast::Layout::kRowMajor, clblast::Transpose::kYes, clblast::Transpose::kNo, 3, 3,
                         n.size(), T(1), a(), 0, 3, a(), 0, 3, T(0), c(), 0, 3, &q),
        "GEMM (moment tensor)");
  const auto m = download<T>(queue_, c, 9);
  Mat3 out;
  for (int k = 0; k < 9; ++k) out[k] = m[k];
  return out;
}

template <class T>
std::vector<Vec3> ClblastLinalg::rotate_as(const Mat3& r, const std::vector<Vec3>& v) const {
  const auto a = upload(context_, queue_, flatten<T>(v));
  std::vector<T> rt(r.begin(), r.end());
  const auto b = upload(context_, queue_, rt);
  const auto c = zeroed<T>(context_, queue_, 3 * v.size());
  cl_command_queue q = queue_();
  // OUT (n x 3) = V (n x 3) R^T: row i is R v_i.
  check(clblast::Gemm<T>(clblast::Layout::kRowMajor, clblast::Transpose::kNo, clblast::Transpose::kYes, v.size(), 3,
                         3, T(1), a(), 0, 3, b(), 0, 3, T(0), c(), 0, 3, &q),
        "GEMM (frame rotation)");
  const auto flat = download<T>(queue_, c, 3 * v.size());
  std::vector<Vec3> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  return out;
}

template <class T>
void ClblastLinalg::normal_equations_as(const std::vector<double>& x, const std::vector<double>& y,
                                        const std::vector<double>& w, int degree, std::vector<double>& a,
                                        std::vector<double>& b) const {
  const std::size_t k = static_cast<std::size_t>(degree) + 1, n = x.size();
  std::vector<T> v(n * k), yw(n);  // rows sqrt(w_i) x_i^j, so that V^T V carries the weights once
  for (std::size_t i = 0; i < n; ++i) {
    const double s = std::sqrt(w[i]);
    double p = s;
    for (std::size_t j = 0; j < k; ++j) v[i * k + j] = static_cast<T>(p), p *= x[i];
    yw[i] = static_cast<T>(s * y[i]);
  }
  const auto vb = upload(context_, queue_, v);
  const auto yb = upload(context_, queue_, yw);
  const auto ab = zeroed<T>(context_, queue_, k * k);
  const auto bb = zeroed<T>(context_, queue_, k);
  cl_command_queue q = queue_();
  check(clblast::Gemm<T>(clblast::Layout::kRowMajor, clblast::Transpose::kYes, clblast::Transpose::kNo, k, k, n,
                         T(1), vb(), 0, k, vb(), 0, k, T(0), ab(), 0, k, &q),
        "GEMM (normal matrix)");
  check(clblast::Gemv<T>(clblast::Layout::kRowMajor, clblast::Transpose::kYes, n, k, T(1), vb(), 0, k, yb(), 0, 1,
                         T(0), bb(), 0, 1, &q),
        "GEMV (normal right-hand side)");
  const auto af = download<T>(queue_, ab, k * k);
  const auto bf = download<T>(queue_, bb, k);
  a.assign(af.begin(), af.end());
  b.assign(bf.begin(), bf.end());
}

Mat3 ClblastLinalg::moment_tensor(const std::vector<Vec3>& n) const {
  if (n.size() < min_size_ || n.empty()) return cpu_linalg().moment_tensor(n);
  return fp64_ ? moment_tensor_as<double>(n) : moment_tensor_as<float>(n);
}

std::vector<Vec3> ClblastLinalg::rotate(const Mat3& r, const std::vector<Vec3>& v) const {
  if (v.size() < min_size_ || v.empty()) return cpu_linalg().rotate(r, v);
  return fp64_ ? rotate_as<double>(r, v) : rotate_as<float>(r, v);
}

void ClblastLinalg::normal_equations(const std::vector<double>& x, const std::vector<double>& y,
                                     const std::vector<double>& w, int degree, std::vector<double>& a,
                                     std::vector<double>& b) const {
  if (x.size() < min_size_ || x.empty()) return cpu_linalg().normal_equations(x, y, w, degree, a, b);
  if (fp64_) return normal_equations_as<double>(x, y, w, degree, a, b);
  normal_equations_as<float>(x, y, w, degree, a, b);
}

}  // namespace gcstream::analysis
