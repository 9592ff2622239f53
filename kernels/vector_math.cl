// Shared by the CPU force kernels (direct_vector.cl, tree_walk.cl): VW-wide float
// vector types, 2/r computed fast where the compiler has the x86 estimate, and the
// target loading and softened pair interaction both kernels use.
// PoCL lowers rsqrt() to a full-precision sqrt and divide, which cost more than the
// rest of an interaction; the estimate plus one Newton step, 2/r = y (3 - r^2 y^2), is
// accurate to float precision. The factor 2 is removed once per partial sum.

#ifndef VW
#define VW 16
#endif

#define GC_CAT_(a, b) a##b
#define GC_CAT(a, b) GC_CAT_(a, b)
#define floatv GC_CAT(float, VW)
#define doublev GC_CAT(double, VW)
#define uintv GC_CAT(uint, VW)
#define vloadv GC_CAT(vload, VW)
#define vstorev GC_CAT(vstore, VW)
#define convert_doublev GC_CAT(convert_double, VW)
#define intv GC_CAT(int, VW)

// GC_X86_RSQRT asks for the estimate; where the compiler lacks the builtins (Intel's
// runtime, AVX2-only CPUs at VW=16, GPUs) the portable GC_RSQRT serves instead, without
// a failed build. gc_rsqrt_path() tells the host which one was compiled.
#if defined(GC_X86_RSQRT) && defined(__has_builtin)
#if VW == 16 && defined(__AVX512F__) && __has_builtin(__builtin_ia32_rsqrt14ps512_mask)
#define GC_RSQRT_ESTIMATE(x) __builtin_ia32_rsqrt14ps512_mask((x), (floatv)(0.0f), (ushort)0xffff)
#elif VW == 8 && defined(__AVX__) && __has_builtin(__builtin_ia32_rsqrtps256)
#define GC_RSQRT_ESTIMATE(x) __builtin_ia32_rsqrtps256(x)
#endif
#endif

#if defined(GC_RSQRT_ESTIMATE)
#define GC_RSQRT_PATH 1
inline floatv gc_twice_inv_r(floatv r2) {
  const floatv y = GC_RSQRT_ESTIMATE(r2);
  return y * fma(-r2, y * y, 3.0f);
}
#elif defined(GC_RSQRT_NEWTON)
// The implementation's native_rsqrt (a hardware estimate on CPUs: 2^-12..2^-14 relative
// on Intel's runtime, too coarse alone) refined by the same Newton step.
#define GC_RSQRT_PATH 0
inline floatv gc_twice_inv_r(floatv r2) {
  const floatv y = native_rsqrt(r2);
  return y * fma(-r2, y * y, 3.0f);
}
#else
#define GC_RSQRT_PATH 0
inline floatv gc_twice_inv_r(floatv r2) { return 2.0f * GC_RSQRT(r2); }
#endif

// 1 when the x86 estimate was compiled, 0 for GC_RSQRT.
__kernel void gc_rsqrt_path(__global int* path) { path[0] = GC_RSQRT_PATH; }

// Lane l of the targets: sorted source i's position and half softening into the lane
// arrays (later loaded as vectors), its index into tid. Returns the source.
inline float4 gc_load_target(const uint l, const uint i, __global const float4* src,
                             __global const float* src_half_eps, float* tx, float* ty, float* tz, float* th,
                             uint* tid) {
  const float4 s = src[i];
  tid[l] = i;
  tx[l] = s.x;
  ty[l] = s.y;
  tz[l] = s.z;
  th[l] = src_half_eps[i];
  return s;
}

// The first nv target vectors from the lane arrays, with their sums zeroed.
inline void gc_target_vectors(const uint nv, const float* tx, const float* ty, const float* tz, const float* th,
                              const uint* tid, floatv* xi, floatv* yi, floatv* zi, floatv* hi, uintv* ti,
                              floatv* bx, floatv* by, floatv* bz, floatv* bp) {
  for (uint v = 0; v < nv; ++v) {
    xi[v] = vloadv(v, tx);
    yi[v] = vloadv(v, ty);
    zi[v] = vloadv(v, tz);
    hi[v] = vloadv(v, th);
    ti[v] = vloadv(v, tid);
    bx[v] = by[v] = bz[v] = bp[v] = 0.0f;
  }
}

// One source s (G m in .w, half softening hj) against VW targets at (xi, yi, zi) with
// half softenings hi: pair softening e = hi + hj (Plummer, eps_ij = (eps_i + eps_j) / 2).
// Returns 2/r and the separation (dx, dy, dz); a pair at r = 0 (coincident,
// unsoftened) gets 0, as in the host reference (1/sqrt(0) * 0 would be NaN), and so do
// the lanes set in skip (the self pair).
inline floatv gc_pair_twice_inv_r(const float4 s, const float hj, const floatv xi, const floatv yi, const floatv zi,
                                  const floatv hi, const intv skip, floatv* dx, floatv* dy, floatv* dz) {
  *dx = s.x - xi;
  *dy = s.y - yi;
  *dz = s.z - zi;
  const floatv e = hi + hj;
  const floatv r2 = fma(*dx, *dx, fma(*dy, *dy, fma(*dz, *dz, e * e)));
  floatv w = gc_twice_inv_r(r2);               /* 2/r */
  w = select(w, (floatv)(0.0f), r2 == 0.0f);   /* r = 0: no force */
  return select(w, (floatv)(0.0f), skip);
}

// The pair's 8 x acceleration into (bx, by, bz) and 2 x potential into bp (sums in the
// units of 2/r).
inline void gc_softened_pair(const float4 s, const float hj, const floatv xi, const floatv yi, const floatv zi,
                             const floatv hi, const intv skip, floatv* bx, floatv* by, floatv* bz, floatv* bp) {
  floatv dx, dy, dz;
  const floatv w = gc_pair_twice_inv_r(s, hj, xi, yi, zi, hi, skip, &dx, &dy, &dz);
  const floatv mw = s.w * w;                   /* 2 m/r */
  const floatv mw3 = mw * w * w;               /* 8 m/r^3 */
  *bx = fma(mw3, dx, *bx);
  *by = fma(mw3, dy, *by);
  *bz = fma(mw3, dz, *bz);
  *bp -= mw;
}

// The pair's 2 x potential alone, as gc_softened_pair sums it (for callers that need
// potentials only: the diagnostics' unbinding).
inline void gc_softened_potential(const float4 s, const float hj, const floatv xi, const floatv yi,
                                  const floatv zi, const floatv hi, const intv skip, floatv* bp) {
  floatv dx, dy, dz;
  const floatv w = gc_pair_twice_inv_r(s, hj, xi, yi, zi, hi, skip, &dx, &dy, &dz);
  const floatv mw = s.w * w;                   /* 2 m/r */
  *bp -= mw;
}
