// Tree build, step 1: the bounding box (with a check for non-finite input) and the
// Morton keys of the particles relative to it.
//
// Keys interleave 21 bits per axis (63 bits): a 600 kpc box (a Dehnen halo sampled to
// 99.5% of its mass) still resolves 0.3 pc, below the GC's 2 pc softening.

#define TREE_KEY_BITS 21

// Per chunk: min and max of the finite coordinates, the mass sum, and the number of
// particles with a NaN or infinite coordinate or mass. The host reduces the chunks
// (a few dozen values) and validates the input before anything else runs.
__kernel void tree_bounds_partial(const uint n, const uint chunk, __global const double4* pos,
                                  __global const double* mass, __global double4* lo_out, __global double4* hi_out,
                                  __global double2* mass_bad_out) {
  const uint c = get_global_id(0);
  const uint b = min(n, c * chunk), e = min(n, b + chunk);
  double4 lo = (double4)(INFINITY), hi = (double4)(-INFINITY);
  double m = 0.0, bad = 0.0;
  for (uint i = b; i < e; ++i) {
    const double4 p = pos[i];
    const double mi = mass[i];
    if (!isfinite(p.x) || !isfinite(p.y) || !isfinite(p.z) || !isfinite(mi)) {
      bad += 1.0;
      continue;
    }
    lo = fmin(lo, p);
    hi = fmax(hi, p);
    m += mi;
  }
  lo_out[c] = lo;
  hi_out[c] = hi;
  mass_bad_out[c] = (double2)(m, bad);
}

// The 21 low bits of each lane spread to every third bit (lane-wise: vectorizes).
inline ulong4 tree_spread_bits(uint4 v) {
  ulong4 x = convert_ulong4(v & 0x1fffffu);
  x = (x | x << 32) & 0x1f00000000ffffUL;
  x = (x | x << 16) & 0x1f0000ff0000ffUL;
  x = (x | x << 8) & 0x100f00f00f00f00fUL;
  x = (x | x << 4) & 0x10c30c30c30c30c3UL;
  x = (x | x << 2) & 0x1249249249249249UL;
  return x;
}

inline uint4 tree_cell_coordinate(double4 x, double lo, double scale) {
  const double4 c = floor((x - lo) * scale);
  return convert_uint4(clamp(c, 0.0, (double)((1u << TREE_KEY_BITS) - 1u)));
}

// key = x bit, y bit, z bit per level, most significant level first; value = index.
// Four particles per item, in vectors (PoCL leaves the scalar form unvectorized);
// lanes past n repeat the last particle and are not stored.
__kernel void tree_keys(const uint n, __global const double4* pos, const double4 lo, const double scale,
                        __global ulong* keys, __global uint* values) {
  const uint b = 4 * get_global_id(0);
  if (b >= n) return;
  const double4 p0 = pos[b], p1 = pos[min(b + 1, n - 1)], p2 = pos[min(b + 2, n - 1)], p3 = pos[min(b + 3, n - 1)];
  const ulong4 k = tree_spread_bits(tree_cell_coordinate((double4)(p0.x, p1.x, p2.x, p3.x), lo.x, scale)) << 2 |
                   tree_spread_bits(tree_cell_coordinate((double4)(p0.y, p1.y, p2.y, p3.y), lo.y, scale)) << 1 |
                   tree_spread_bits(tree_cell_coordinate((double4)(p0.z, p1.z, p2.z, p3.z), lo.z, scale));
  const ulong kk[4] = {k.s0, k.s1, k.s2, k.s3};
  for (uint l = 0; l < 4 && b + l < n; ++l) {
    keys[b + l] = kk[l];
    values[b + l] = b + l;
  }
}
