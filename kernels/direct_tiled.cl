// Softened direct summation for GPUs: one target per work item; the work group loads
// WGS sources at a time into local memory and every item sums over the tile.
// Same pair softening, self-pair exclusion and precision rules as direct_vector.cl.

#ifndef WGS
#define WGS 128
#endif
#ifndef UNROLL
#define UNROLL 8
#endif

__kernel __attribute__((reqd_work_group_size(WGS, 1, 1)))
void direct_tiled(const uint n_targets, __global const uint* target_index, const int use_index,
                  const uint n_sources, __global const float4* src, __global const float* src_half_eps,
                  __global double4* acc_pot) {
  __local float4 tile[WGS];
  __local float tile_h[WGS];
  const uint k = get_global_id(0);
  const uint lid = get_local_id(0);
  const bool active = k < n_targets;  // inactive items still help load tiles
  const uint i = active ? gc_target(target_index, use_index, k) : 0;
  const float4 si = src[i];
  const float hi = src_half_eps[i];

  double ax = 0.0, ay = 0.0, az = 0.0, pot = 0.0;
  for (uint t = 0; t < n_sources; t += WGS) {
    const uint j = t + lid;
    // Padding sources have zero mass (and r^2 > 0): they contribute exactly nothing.
    tile[lid] = j < n_sources ? src[j] : (float4)(0.0f);
    tile_h[lid] = j < n_sources ? src_half_eps[j] : 1.0f;
    barrier(CLK_LOCAL_MEM_FENCE);
    float bx = 0.0f, by = 0.0f, bz = 0.0f, bp = 0.0f;
#pragma unroll UNROLL
    for (uint q = 0; q < WGS; ++q) {
      const float4 s = tile[q];
      const float dx = s.x - si.x, dy = s.y - si.y, dz = s.z - si.z;
      const float e = hi + tile_h[q];
      const float r2 = fma(dx, dx, fma(dy, dy, fma(dz, dz, e * e)));
      // No pair with itself, and none at r = 0 (coincident, unsoftened: 1/sqrt(0) * 0 is NaN).
      const float rinv = (t + q == i || r2 == 0.0f) ? 0.0f : GC_RSQRT(r2);
      const float mr = s.w * rinv;
      const float mr3 = mr * rinv * rinv;
      bx = fma(mr3, dx, bx);
      by = fma(mr3, dy, by);
      bz = fma(mr3, dz, bz);
      bp -= mr;
    }
    ax += bx;
    ay += by;
    az += bz;
    pot += bp;
    barrier(CLK_LOCAL_MEM_FENCE);
  }
  if (!active) return;
  acc_pot[i] = (double4)(ax, ay, az, pot);
}
