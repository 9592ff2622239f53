// Shared by the CPU force kernels (direct_vector.cl, tree_walk.cl): VW-wide float
// vector types, and 2/r computed fast where the compiler has the x86 estimate.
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
