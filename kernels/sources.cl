// Packs double-precision particle state into the float32 source arrays the force
// kernels read: positions relative to a reference point (so float32 keeps the
// 2 pc scale far from the origin), G*m in .w, and half the softening length.

__kernel void pack_sources(const uint n, __global const double4* pos, __global const double* mass,
                           __global const float* softening, const double4 reference, const double G,
                           __global float4* src, __global float* src_half_eps) {
  const uint i = get_global_id(0);
  if (i >= n) return;
  const double4 p = pos[i];
  src[i] = (float4)((float)(p.x - reference.x), (float)(p.y - reference.y), (float)(p.z - reference.z),
                    (float)(G * mass[i]));
  src_half_eps[i] = 0.5f * softening[i];
}
