// Tree build, step 3: mass, centre of mass, second moments and softening statistics of
// every node (double precision, one level at a time from the deepest), then the
// float32 cell records the walk reads. The leaves sum the walk's float sources in
// double (positions relative to the reference to float rounding, ~6e-8 of their
// distance from it, which the walk's float records round to as well; m = (G m) / G).
//
// Second moments S_ij = sum m (x - com)_i (x - com)_j are kept in full (not only their
// traceless part): with Plummer softening the trace contributes at order eps^2.
// Softening enters through the mass-weighted mean of h = eps/2 and of h^2, so that the
// cell's e^2 = h_t^2 + 2 h_t <h> + <h^2> matches sum m (h_t + h_j)^2 / M exactly.

#ifndef TREE_KEY_BITS
#define TREE_KEY_BITS 21
#endif

// A sorted source (float x, y, z relative to the reference, G m) as (x, y, z, m) in double.
inline double4 tree_source_double(const float4 s, const double inv_G) {
  return (double4)(convert_double3(s.xyz), (double)s.w * inv_G);
}

// com_m: (com relative to the reference, mass); second: (Sxx, Syy, Szz, Sxy, Sxz, Syz, <h>, <h^2>).
__kernel void tree_moments(const uint first, const uint count, __global const uint4* node,
                           __global const float4* src, const double inv_G, __global const float* src_half_eps,
                           __global double4* com_m, __global double8* second, __global float* h_max,
                           __global double* b_max) {
  const uint j = get_global_id(0);
  if (j >= count) return;
  const uint k = first + j;
  const uint4 nd = node[k];
  const uint nchild = nd.w >> 8;
  double m = 0.0;
  double3 mx = (double3)(0.0);
  double8 s = (double8)(0.0);
  float hm = 0.0f;
  double b = 0.0;  // the largest distance of a particle from the centre of mass (bound)
  if (nchild == 0) {
    for (uint i = nd.x; i < nd.x + nd.y; ++i) {
      const double4 p = tree_source_double(src[i], inv_G);
      m += p.w;
      mx += p.w * p.xyz;
    }
    const double3 c = m > 0.0 ? mx / m : convert_double3(src[nd.x].xyz);
    for (uint i = nd.x; i < nd.x + nd.y; ++i) {
      const double4 p = tree_source_double(src[i], inv_G);
      const double3 d = p.xyz - c;
      const double h = src_half_eps[i];
      s += p.w * (double8)(d.x * d.x, d.y * d.y, d.z * d.z, d.x * d.y, d.x * d.z, d.y * d.z, h, h * h);
      hm = fmax(hm, (float)h);
      b = fmax(b, length(d));
    }
    com_m[k] = (double4)(c, m);
  } else {
    for (uint c = nd.z; c < nd.z + nchild; ++c) {
      const double4 cm = com_m[c];
      m += cm.w;
      mx += cm.w * cm.xyz;
    }
    const double3 c = m > 0.0 ? mx / m : com_m[nd.z].xyz;
    for (uint ch = nd.z; ch < nd.z + nchild; ++ch) {
      const double4 cm = com_m[ch];
      const double3 d = cm.xyz - c;
      const double8 sc = second[ch];
      // Parallel axes; the softening means are carried as mass-weighted sums.
      s += (double8)(sc.s0123, sc.s45, 0.0, 0.0) +
           cm.w * (double8)(d.x * d.x, d.y * d.y, d.z * d.z, d.x * d.y, d.x * d.z, d.y * d.z, sc.s6, sc.s7);
      hm = fmax(hm, h_max[ch]);
      b = fmax(b, length(d) + b_max[ch]);
    }
    com_m[k] = (double4)(c, m);
  }
  if (m > 0.0) {
    s.s6 /= m;
    s.s7 /= m;
  } else {
    s.s67 = (double2)(hm, hm * hm);
  }
  second[k] = s;
  h_max[k] = hm;
  b_max[k] = b;
}

inline uint tree_compact_bits(ulong x) {
  x &= 0x1249249249249249UL;
  x = (x ^ (x >> 2)) & 0x10c30c30c30c30c3UL;
  x = (x ^ (x >> 4)) & 0x100f00f00f00f00fUL;
  x = (x ^ (x >> 8)) & 0x1f0000ff0000ffUL;
  x = (x ^ (x >> 16)) & 0x1f00000000ffffUL;
  x = (x ^ (x >> 32)) & 0x1fffffUL;
  return (uint)x;
}

// Opening radius (use_bmax = 0, the default): side/theta plus the distance of the centre
// of mass from the cell's geometric centre (the guard for an off-centre centre of mass;
// it also keeps every cell open for targets inside it when theta < 1.15).
// use_bmax = 1: as Gasoline/PKDGRAV, 2 b_max / (sqrt(3) theta) with b_max the largest
// distance of the cell's particles from its centre of mass (side/theta for a cube
// filled to its corners, smaller for sparse cells): ~20% faster at equal theta on the
// GC-in-subhalo body, but 15x larger 99th-percentile errors on a thin disk.
//
// The walk's records: walk = (com, G M, opening radius, max h or -1 | start, count << 4 | nchild),
// six floats held as their bits and two integers in one uint8,
// with start the first child (internal node) or first particle (leaf), one 32-byte
// record per node so that a visit touches one cache line; quad = (G S, <h>, <h^2>),
// read only for accepted cells. The opening radius is side/theta plus the distance of the centre of
// mass from the cell's geometric centre (the guard for an off-centre centre of mass,
// which also keeps every cell open for targets inside it when theta < 1.15).
__kernel void tree_pack(const uint n_nodes, __global const uint4* node, __global const ulong* keys,
                        __global const double4* com_m, __global const double8* second, __global const float* h_max,
                        __global const double* b_max, const int use_bmax,
                        const double4 box_lo, const double box_side, const double inv_theta, const double G,
                        const int refit, __global double* centre_offset, __global uint8* walk,
                        __global float8* quad) {
  const uint k = get_global_id(0);
  if (k >= n_nodes) return;
  const uint4 nd = node[k];
  const uint level = nd.w & 255u;
  const ulong key = keys[nd.x];
  const uint shift = TREE_KEY_BITS - level;
  const double side = box_side / (double)(1u << level);
  const double3 cell = (double3)(tree_compact_bits(key >> 2) >> shift, tree_compact_bits(key >> 1) >> shift,
                                 tree_compact_bits(key) >> shift);
  const double3 centre = box_lo.xyz + (cell + 0.5) * side;
  const double4 cm = com_m[k];
  const double8 s = second[k];
  // The b_max bound also holds the default radius up where particles have drifted out
  // of their cell since the keys were made (a refit tree, see TreeBuilder::refit).
  const double r_bmax = 1.1547005383792515 * b_max[k] * inv_theta;
  // A refit keeps the build's offset: the cell's particles have moved on with their
  // centre of mass (a GC crosses 100 pc in a 0.5 Myr substep), away from the keys' cells,
  // and the distance from those would open every cell near the GC.
  if (!refit) centre_offset[k] = length(cm.xyz - centre);
  const double r_open = use_bmax ? r_bmax : fmax(side * inv_theta + centre_offset[k], r_bmax);
  const uint nchild = nd.w >> 8;
  // Floats go into the uint record by their bits; the integers are never floats (a
  // small integer's bits are a denormal, which GPU drivers may flush or canonicalise).
  const float4 f4 = (float4)((float)cm.x, (float)cm.y, (float)cm.z, (float)(G * cm.w));
  // The softening radius is needed only where the cell's softenings differ (the mean
  // e^2 above is exact for one softening, at any distance): -1 marks a single one.
  const bool one_softening = s.s7 - s.s6 * s.s6 <= 1e-9 * s.s7;
  const float2 f2 = (float2)((float)r_open, one_softening ? -1.0f : h_max[k]);
  walk[k] = (uint8)(as_uint4(f4), as_uint2(f2), nchild ? nd.z : nd.x, nd.y << 4 | nchild);
  quad[k] = (float8)((float)(G * s.s0), (float)(G * s.s1), (float)(G * s.s2), (float)(G * s.s3), (float)(G * s.s4),
                     (float)(G * s.s5), (float)s.s6, (float)s.s7);
}
