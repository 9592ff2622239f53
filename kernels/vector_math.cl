// Shared by the CPU force kernels (direct_vector.cl, tree_walk.cl): VW-wide float
// vector types, and 2/r computed fast where the host found the x86 estimate builds.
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

#if defined(GC_X86_RSQRT)
#if VW == 16 && defined(__AVX512F__)
#define GC_RSQRT_ESTIMATE(x) __builtin_ia32_rsqrt14ps512_mask((x), (floatv)(0.0f), (ushort)0xffff)
#elif VW == 8 && defined(__AVX__)
#define GC_RSQRT_ESTIMATE(x) __builtin_ia32_rsqrtps256(x)
#else
#error "GC_X86_RSQRT needs AVX-512 with VW=16 or AVX with VW=8"
#endif
inline floatv gc_twice_inv_r(floatv r2) {
  const floatv y = GC_RSQRT_ESTIMATE(r2);
  return y * fma(-r2, y * y, 3.0f);
}
#else
inline floatv gc_twice_inv_r(floatv r2) { return 2.0f * GC_RSQRT(r2); }
#endif
