// Softened direct summation for CPU devices: each work item owns VW target particles
// held in explicit float vectors and streams all sources past them (one broadcast
// load per source). PoCL turns this into full-width SIMD, which its work-item
// vectoriser does not manage for the naive one-target-per-item loop.
//
// Pair softening eps_ij = (eps_i + eps_j) / 2 (Plummer). Sources carry G*m in .w and
// half their softening, so e = h_i + h_j. A target's pair with itself is excluded by
// index (exactly, whatever its softening); only the source blocks that can hold a
// target pay for that test. A pair at r = 0 (coincident, unsoftened) contributes
// nothing, as in the host reference (1/sqrt(0) * 0 would be NaN). Sums run in float32 over blocks of BLOCK sources and in
// double across blocks.

#ifndef BLOCK
#define BLOCK 1024
#endif

// VW, floatv and friends, gc_load_target() and gc_softened_pair() come from vector_math.cl.

// Built with GC_POTENTIAL_ONLY the kernel sums potentials alone (accelerations 0): the
// same potentials, bitwise, at ~0.6x the operations per pair.
#ifdef GC_POTENTIAL_ONLY
#define GC_DIRECT_PAIR(s, hj, skip) gc_softened_potential(s, hj, xi, yi, zi, hi, skip, &bp)
#else
#define GC_DIRECT_PAIR(s, hj, skip) gc_softened_pair(s, hj, xi, yi, zi, hi, skip, &bx, &by, &bz, &bp)
#endif

__kernel void direct_vector(const uint n_targets, __global const uint* target_index, const int use_index,
                            const uint n_sources, __global const float4* src, __global const float* src_half_eps,
                            __global double4* acc_pot) {
  const uint first = get_global_id(0) * VW;
  if (first >= n_targets) return;
  const uint count = min((uint)VW, n_targets - first);

  float tx[VW], ty[VW], tz[VW], th[VW];
  uint tid[VW];
  for (uint l = 0; l < VW; ++l) {
    // Lanes past the end repeat the last target; their results are not stored.
    gc_load_target(l, gc_target(target_index, use_index, first + min(l, count - 1)), src, src_half_eps, tx, ty, tz,
                   th, tid);
  }
  const floatv xi = vloadv(0, tx), yi = vloadv(0, ty), zi = vloadv(0, tz), hi = vloadv(0, th);
  const uintv ti = vloadv(0, tid);
  // Targets of an index list can be anywhere; otherwise they are [first, first + VW).
  const uint self_lo = use_index ? 0 : first;
  const uint self_hi = use_index ? n_sources : first + VW;

  doublev ax = 0.0, ay = 0.0, az = 0.0, pot = 0.0;
  for (uint j0 = 0; j0 < n_sources; j0 += BLOCK) {
    const uint j1 = min(j0 + BLOCK, n_sources);
    floatv bx = 0.0f, by = 0.0f, bz = 0.0f, bp = 0.0f;
    if (j1 <= self_lo || j0 >= self_hi) {
      for (uint j = j0; j < j1; ++j) GC_DIRECT_PAIR(src[j], src_half_eps[j], (intv)(0));
    } else {
      for (uint j = j0; j < j1; ++j) GC_DIRECT_PAIR(src[j], src_half_eps[j], ti == (uintv)(j));
    }
    ax += convert_doublev(0.125f * bx);
    ay += convert_doublev(0.125f * by);
    az += convert_doublev(0.125f * bz);
    pot += convert_doublev(0.5f * bp);
  }

  double ox[VW], oy[VW], oz[VW], op[VW];
  vstorev(ax, 0, ox);
  vstorev(ay, 0, oy);
  vstorev(az, 0, oz);
  vstorev(pot, 0, op);
  for (uint l = 0; l < count; ++l) acc_pot[tid[l]] = (double4)(ox[l], oy[l], oz[l], op[l]);
}
