// Shared definitions, joined before every kernel file.
// Particle state is double (cl_khr_fp64 is required); force arithmetic is float32.
#pragma OPENCL EXTENSION cl_khr_fp64 : enable

// Reciprocal square root used by the force kernels. The host may pick another
// (-DGC_RSQRT=native_rsqrt) where it is both faster and accurate enough.
#ifndef GC_RSQRT
#define GC_RSQRT rsqrt
#endif

// The particle a work item handles: entry k of an index list, or k itself.
inline uint gc_target(__global const uint* index, int use_index, uint k) {
  return use_index ? index[k] : k;
}
