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

inline ulong tree_spread_bits(uint v) {
  ulong x = v & 0x1fffffu;
  x = (x | x << 32) & 0x1f00000000ffffUL;
  x = (x | x << 16) & 0x1f0000ff0000ffUL;
  x = (x | x << 8) & 0x100f00f00f00f00fUL;
  x = (x | x << 4) & 0x10c30c30c30c30c3UL;
  x = (x | x << 2) & 0x1249249249249249UL;
  return x;
}

inline uint tree_cell_coordinate(double x, double lo, double scale) {
  const double c = floor((x - lo) * scale);
  return (uint)clamp(c, 0.0, (double)((1u << TREE_KEY_BITS) - 1u));
}

// key = x bit, y bit, z bit per level, most significant level first; value = index.
__kernel void tree_keys(const uint n, __global const double4* pos, const double4 lo, const double scale,
                        __global ulong* keys, __global uint* values) {
  const uint i = get_global_id(0);
  if (i >= n) return;
  const double4 p = pos[i];
  keys[i] = tree_spread_bits(tree_cell_coordinate(p.x, lo.x, scale)) << 2 |
            tree_spread_bits(tree_cell_coordinate(p.y, lo.y, scale)) << 1 |
            tree_spread_bits(tree_cell_coordinate(p.z, lo.z, scale));
  values[i] = i;
}
