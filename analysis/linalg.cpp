#include "analysis/linalg.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gcstream::analysis {

Vec3 apply(const Mat3& m, const Vec3& v) {
  return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
          m[6] * v.x + m[7] * v.y + m[8] * v.z};
}

SymmetricEigen symmetric_eigen(const Mat3& m) {
  double a[3][3] = {{m[0], m[1], m[2]}, {m[3], m[4], m[5]}, {m[6], m[7], m[8]}};
  double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off <= 1e-36 * diag || off == 0) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const double t = (theta >= 0 ? 1 : -1) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < 3; ++k) {  // A <- A J (columns p, q)
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {  // A <- J^T A (rows p, q)
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int i, int j) { return a[i][i] < a[j][j]; });
  SymmetricEigen e;
  for (int k = 0; k < 3; ++k) {
    const int c = order[k];
    e.values[k] = a[c][c];
    Vec3 u{v[0][c], v[1][c], v[2][c]};
    e.vectors[k] = (1 / norm(u)) * u;
  }
  return e;
}

std::vector<double> solve_spd(std::vector<double> a, std::vector<double> b) {
  const std::size_t k = b.size();
  if (a.size() != k * k) throw std::invalid_argument("solve_spd: matrix and vector sizes differ");
  for (std::size_t j = 0; j < k; ++j) {  // in-place lower Cholesky factor
    double d = a[j * k + j];
    for (std::size_t p = 0; p < j; ++p) d -= a[j * k + p] * a[j * k + p];
    if (!(d > 1e-300)) throw std::runtime_error("least-squares fit is degenerate (too few distinct points for its degree)");
    const double l = std::sqrt(d);
    a[j * k + j] = l;
    for (std::size_t i = j + 1; i < k; ++i) {
      double s = a[i * k + j];
      for (std::size_t p = 0; p < j; ++p) s -= a[i * k + p] * a[j * k + p];
      a[i * k + j] = s / l;
    }
  }
  for (std::size_t i = 0; i < k; ++i) {  // L y = b
    for (std::size_t p = 0; p < i; ++p) b[i] -= a[i * k + p] * b[p];
    b[i] /= a[i * k + i];
  }
  for (std::size_t i = k; i-- > 0;) {  // L^T c = y
    for (std::size_t p = i + 1; p < k; ++p) b[i] -= a[p * k + i] * b[p];
    b[i] /= a[i * k + i];
  }
  return b;
}

Mat3 CpuLinalg::moment_tensor(const std::vector<Vec3>& n) const {
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  for (const auto& u : n) {
    xx += u.x * u.x, xy += u.x * u.y, xz += u.x * u.z;
    yy += u.y * u.y, yz += u.y * u.z, zz += u.z * u.z;
  }
  return {xx, xy, xz, xy, yy, yz, xz, yz, zz};
}

std::vector<Vec3> CpuLinalg::rotate(const Mat3& r, const std::vector<Vec3>& v) const {
  std::vector<Vec3> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = analysis::apply(r, v[i]);
  return out;
}

void CpuLinalg::normal_equations(const std::vector<double>& x, const std::vector<double>& y,
                                 const std::vector<double>& w, int degree, std::vector<double>& a,
                                 std::vector<double>& b) const {
  const std::size_t k = static_cast<std::size_t>(degree) + 1;
  std::vector<double> sums(2 * k - 1, 0.0);  // sum w x^p, p = 0..2 degree (a Hankel matrix)
  b.assign(k, 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (w[i] == 0) continue;
    double p = w[i];
    for (std::size_t j = 0; j < 2 * k - 1; ++j) {
      sums[j] += p;
      if (j < k) b[j] += p * y[i];
      p *= x[i];
    }
  }
  a.assign(k * k, 0.0);
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k; ++j) a[i * k + j] = sums[i + j];
}

const Linalg& cpu_linalg() {
  static const CpuLinalg instance;
  return instance;
}

}  // namespace gcstream::analysis
