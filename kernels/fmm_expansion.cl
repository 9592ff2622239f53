// Cartesian Taylor expansions of the Plummer-softened potential for the cell-cell
// solver (fmm_walk.cl): L2L in double, L2P on float target vectors, the M2L in float
// lanes of source cells.
//
// f(X) = (X^2 + e^2)^-1/2 and its Taylor coefficients a_n = D^n f / n! (multi-index n)
// obey the recurrence of the unsoftened 1/r, because only R^2 grad f = -X f enters it:
//   |n| R^2 a_n = -(2|n| - 1) sum_i X_i a_{n-e_i} - (|n| - 1) sum_i a_{n-2e_i}.
// A source cell (centre of mass c, G M, second moments G S, third moments G O) seen from
// a target centre z gives the local expansion Phi(z + y) = sum_k L_k y^k (|k| <= FMM_ORDER)
//   L_k = -sum_n Q_n C(n+k, k) a_{n+k}(z - c),   Q_n = (-1)^|n| G sum m d^n (d = x - c):
// Q_0 = G M, Q_{e_i+e_j} = G S_ij, Q_n = -G O_n at |n| = 3, with
// C(n+k, k) = prod_i binom(n_i + k_i, k_i) (the dipole vanishes about the centre of mass),
// summed over |n| + |k| <= FMM_ORDER (fmm_m2l_lanes).
// Coefficients are stored by total order, then by (ny + nz), then nz (fmm_index).
// Every loop has constant bounds once inlined: fully unrolled, the indices and
// binomials fold into constants (the looped code was ~10x slower on PoCL).

// Forced: the loops unroll only where order is a constant at the call.
#define FMM_INLINE inline __attribute__((always_inline))

#ifndef FMM_ORDER
#define FMM_ORDER 3
#endif
#define FMM_COEFFS(p) (((p) + 1) * ((p) + 2) * ((p) + 3) / 6)
#define FMM_NL FMM_COEFFS(FMM_ORDER)       // local coefficients
// Source multipoles up to this order: 2 (monopole + quadrupole, 7 terms) or 3 (and the
// octupole, 17 terms); the dipole vanishes about the centre of mass.
#ifndef FMM_SOURCE_ORDER
#define FMM_SOURCE_ORDER 3
#endif
#define FMM_SRC_TERMS (FMM_SOURCE_ORDER == 3 ? 17 : 7)

inline int fmm_index(int nx, int ny, int nz) {
  const int o = nx + ny + nz, t = ny + nz;
  return o * (o + 1) * (o + 2) / 6 + t * (t + 1) / 2 + nz;
}

// binom(a, b) for a, b <= 9 (the L2L reads a, b <= FMM_ORDER <= 6).
__constant double fmm_binom_table[10][10] = {
    {1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {1.0, 2.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {1.0, 3.0, 3.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {1.0, 4.0, 6.0, 4.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {1.0, 5.0, 10.0, 10.0, 5.0, 1.0, 0.0, 0.0, 0.0, 0.0},
    {1.0, 6.0, 15.0, 20.0, 15.0, 6.0, 1.0, 0.0, 0.0, 0.0},
    {1.0, 7.0, 21.0, 35.0, 35.0, 21.0, 7.0, 1.0, 0.0, 0.0},
    {1.0, 8.0, 28.0, 56.0, 70.0, 56.0, 28.0, 8.0, 1.0, 0.0},
    {1.0, 9.0, 36.0, 84.0, 126.0, 126.0, 84.0, 36.0, 9.0, 1.0}};
inline double fmm_binom(int a, int b) { return fmm_binom_table[a][b]; }

// The source terms: monopole, the six second moments (n = 2e_i or e_i + e_j) and the ten
// third moments, in the order of fmm_source_terms.
__constant int fmm_src_n[17][3] = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {1, 1, 0}, {1, 0, 1},
                                   {0, 1, 1}, {3, 0, 0}, {0, 3, 0}, {0, 0, 3}, {2, 1, 0}, {2, 0, 1},
                                   {1, 2, 0}, {0, 2, 1}, {1, 0, 2}, {0, 1, 2}, {1, 1, 1}};

// y^k for |k| <= FMM_ORDER, for double (fmm_powers) and for float target vectors
// (fmm_powers_v).
#define FMM_DEFINE_POWERS(name, T)                                                     \
  FMM_INLINE void name(const T x, const T y, const T z, T* yk) {                       \
    yk[0] = (T)(1.0f);                                                                 \
    _Pragma("unroll") for (int o = 1; o <= FMM_ORDER; ++o)                            \
    _Pragma("unroll") for (int t = 0; t <= o; ++t)                                    \
    _Pragma("unroll") for (int nz = 0; nz <= t; ++nz) {                               \
      const int ny = t - nz, nx = o - t;                                               \
      yk[fmm_index(nx, ny, nz)] = nx > 0   ? x * yk[fmm_index(nx - 1, ny, nz)]         \
                                  : ny > 0 ? y * yk[fmm_index(nx, ny - 1, nz)]         \
                                           : z * yk[fmm_index(nx, ny, nz - 1)];        \
    }                                                                                  \
  }
FMM_DEFINE_POWERS(fmm_powers, double)
FMM_DEFINE_POWERS(fmm_powers_v, floatv)

// The expansion L about z moved to z + d: L'_j = sum_{k >= j} C(k, j) d^(k-j) L_k.
FMM_INLINE void fmm_l2l(const double* L, const double3 d, double* out) {
  double dk[FMM_NL];
  fmm_powers(d.x, d.y, d.z, dk);
  #pragma unroll
  for (int o = 0; o <= FMM_ORDER; ++o)
    #pragma unroll
    for (int t = 0; t <= o; ++t)
      #pragma unroll
      for (int jz = 0; jz <= t; ++jz) {
        const int jy = t - jz, jx = o - t;
        double s = 0.0;
        #pragma unroll
        for (int o2 = o; o2 <= FMM_ORDER; ++o2)
          #pragma unroll
          for (int t2 = 0; t2 <= o2; ++t2)
            #pragma unroll
            for (int kz = 0; kz <= t2; ++kz) {
              const int ky = t2 - kz, kx = o2 - t2;
              if (kx < jx || ky < jy || kz < jz) continue;
              s += fmm_binom(kx, jx) * fmm_binom(ky, jy) * fmm_binom(kz, jz) *
                   dk[fmm_index(kx - jx, ky - jy, kz - jz)] * L[fmm_index(kx, ky, kz)];
            }
        out[fmm_index(jx, jy, jz)] = s;
      }
}

// (a, Phi) at VW targets z + y from the expansion (a = -grad Phi), in float, each lane
// from the slot its mask selects (slot1: lanes whose targets take the second softening's
// expansion, L + FMM_NL). Float rounding (~1e-7) stays far below the expansion's
// truncation (>= 1e-5), and VW targets at once cost what one did in double.
FMM_INLINE void fmm_l2p_vectors(const float* L, const intv slot1, const floatv yx, const floatv yy, const floatv yz,
                                floatv* ax, floatv* ay, floatv* az, floatv* phi) {
  floatv yk[FMM_NL];
  fmm_powers_v(yx, yy, yz, yk);
  floatv p = 0.0f, gx = 0.0f, gy = 0.0f, gz = 0.0f;
  #pragma unroll
  for (int o = 0; o <= FMM_ORDER; ++o)
    #pragma unroll
    for (int t = 0; t <= o; ++t)
      #pragma unroll
      for (int kz = 0; kz <= t; ++kz) {
        const int ky = t - kz, kx = o - t, k = fmm_index(kx, ky, kz);
        const floatv l = select((floatv)(L[k]), (floatv)(L[FMM_NL + k]), slot1);
        p = fma(l, yk[k], p);
        if (kx > 0) gx = fma((float)kx * l, yk[fmm_index(kx - 1, ky, kz)], gx);
        if (ky > 0) gy = fma((float)ky * l, yk[fmm_index(kx, ky - 1, kz)], gy);
        if (kz > 0) gz = fma((float)kz * l, yk[fmm_index(kx, ky, kz - 1)], gz);
      }
  *ax = -gx;
  *ay = -gy;
  *az = -gz;
  *phi = p;
}

// ---- Float lanes: FMM_LANES source cells at once (explicit vectors on CPUs, 1 on GPUs).
// The M2L dominates the solver's cost; in double scalar code it ran ~1e7 per second on
// two cores. Float keeps the expansions' relative rounding at ~1e-6, far below the
// truncation errors the acceptance criterion allows (>= 1e-5).
#ifndef FMM_LANES
#define FMM_LANES 8
#endif
#define FMM_CAT2(a, b) a##b
#define FMM_CAT(a, b) FMM_CAT2(a, b)
#if FMM_LANES == 1
typedef float fmm_vec;
#define FMM_VLOAD(p) (*(p))
#define FMM_VSTORE(v, p) (*(p) = (v))
#else
typedef FMM_CAT(float, FMM_LANES) fmm_vec;
#define FMM_VLOAD(p) FMM_CAT(vload, FMM_LANES)(0, p)
#define FMM_VSTORE(v, p) FMM_CAT(vstore, FMM_LANES)(v, 0, p)
#endif

// The derivatives A_n = D^n f = n! a_n for |n| <= FMM_ORDER at X = (x, y, z), lane by
// lane (e^2 in R^2 = X^2 + e^2). With a_n = A_n / n! the recurrence above reads
//   |n| R^2 A_n = -(2|n| - 1) sum_i n_i X_i A_{n-e_i} - (|n| - 1) sum_i n_i (n_i - 1) A_{n-2e_i}
// (the n_i fold into constants), and the M2L's binomials drop out (fmm_m2l_lanes).
FMM_INLINE void fmm_derivatives_lanes(const fmm_vec x, const fmm_vec y, const fmm_vec z, const fmm_vec e2,
                                      fmm_vec* A) {
  const fmm_vec inv_R2 = 1.0f / (x * x + y * y + z * z + e2);
  A[0] = sqrt(inv_R2);
  #pragma unroll
  for (int o = 1; o <= FMM_ORDER; ++o) {
    const fmm_vec scale = inv_R2 * (-1.0f / o);
    #pragma unroll
    for (int t = 0; t <= o; ++t) {
      #pragma unroll
      for (int nz = 0; nz <= t; ++nz) {
        const int ny = t - nz, nx = o - t;
        fmm_vec s = 0.0f;
        if (nx > 0) s = fma((float)((2 * o - 1) * nx) * x, A[fmm_index(nx - 1, ny, nz)], s);
        if (ny > 0) s = fma((float)((2 * o - 1) * ny) * y, A[fmm_index(nx, ny - 1, nz)], s);
        if (nz > 0) s = fma((float)((2 * o - 1) * nz) * z, A[fmm_index(nx, ny, nz - 1)], s);
        if (nx > 1) s = fma((fmm_vec)((float)((o - 1) * nx * (nx - 1))), A[fmm_index(nx - 2, ny, nz)], s);
        if (ny > 1) s = fma((fmm_vec)((float)((o - 1) * ny * (ny - 1))), A[fmm_index(nx, ny - 2, nz)], s);
        if (nz > 1) s = fma((fmm_vec)((float)((o - 1) * nz * (nz - 1))), A[fmm_index(nx, ny, nz - 2)], s);
        A[fmm_index(nx, ny, nz)] = s * scale;
      }
    }
  }
}

// n! for n <= 9, folded to a constant where n is one.
FMM_INLINE float fmm_factorial(const int n) {
  float f = 1.0f;
  #pragma unroll
  for (int i = 2; i <= 9; ++i) f *= i <= n ? (float)i : 1.0f;
  return f;
}

// Adds to the lanes' accumulators L (orders <= FMM_ORDER) the expansion about the target
// centre of a source with terms Q (Q_n = (-1)^|n| G sum m d^n, d = x - c: G M, G S_ij,
// -G O_ijk) at X = z - c, softening e2. With C(n+k, k) a_{n+k} = A_{n+k} / (n! k!):
// L_k -= (1 / k!) sum_n (Q_n / n!) A_{n+k}, one fma per term. The terms are kept to total
// order |n| + |k| <= FMM_ORDER (as falcON's and GADGET-4's Cartesian expansions): a
// source's quadrupole enters L up to order FMM_ORDER - 2, its octupole to FMM_ORDER - 3.
// Both truncations, ~(b_S / d)^|n| (b_T / d)^|k|, are of one order in (b_S + b_T) / d;
// on bench tree's bodies at order 5 this left the errors within 5% of keeping every
// quadrupole term (which needed derivatives to order 7: 120 instead of 56), at 0.88x
// (1.43e5 body) and 0.92x (1.34e6) the time of an evaluation (README).
FMM_INLINE void fmm_m2l_lanes(const fmm_vec x, const fmm_vec y, const fmm_vec z, const fmm_vec e2,
                              const fmm_vec* Q, fmm_vec* L) {
  fmm_vec A[FMM_NL];
  fmm_derivatives_lanes(x, y, z, e2, A);
  fmm_vec Qn[FMM_SRC_TERMS];
  #pragma unroll
  for (int q = 0; q < FMM_SRC_TERMS; ++q) {
    const float inv_nfact =
        1.0f / (fmm_factorial(fmm_src_n[q][0]) * fmm_factorial(fmm_src_n[q][1]) * fmm_factorial(fmm_src_n[q][2]));
    Qn[q] = inv_nfact == 1.0f ? Q[q] : Q[q] * inv_nfact;
  }
  #pragma unroll
  for (int o = 0; o <= FMM_ORDER; ++o) {
    #pragma unroll
    for (int t = 0; t <= o; ++t) {
      #pragma unroll
      for (int kz = 0; kz <= t; ++kz) {
        const int ky = t - kz, kx = o - t;
        fmm_vec s = 0.0f;
        #pragma unroll
        for (int q = 0; q < FMM_SRC_TERMS; ++q) {
          const int nx = fmm_src_n[q][0], ny = fmm_src_n[q][1], nz = fmm_src_n[q][2];
          if (nx + ny + nz + o <= FMM_ORDER) s = fma(Qn[q], A[fmm_index(nx + kx, ny + ky, nz + kz)], s);
        }
        const float inv_kfact = 1.0f / (fmm_factorial(kx) * fmm_factorial(ky) * fmm_factorial(kz));
        L[fmm_index(kx, ky, kz)] = fma((fmm_vec)(-inv_kfact), s, L[fmm_index(kx, ky, kz)]);
      }
    }
  }
}
