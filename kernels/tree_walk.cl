// The tree walk: forces on groups of NV x VW targets that share one traversal.
//
// A group is a chunk of NV x VW consecutive particles in key order, so it is compact in
// space; an active list walks the chunks holding its particles (tree_targets.cl) and
// keeps only their results. One work item walks the tree for its group with the
// group's bounding box: a cell is accepted when the box is farther from the cell's
// centre of mass than its opening radius (tree_pack in tree_moments.cl) and, for a cell
// whose particles' softenings differ, than soft_open times the largest pair softening
// (h_group + h_cell): its mean e^2 is exact only for one softening. Accepted cells act as
// softened monopole + quadrupole, opened leaves particle by particle with the exact
// pair softening and the self-pair excluded by index. The targets live in NV explicit
// VW-wide vectors (PoCL turns these into full-width SIMD, see direct_vector.cl), so
// each scalar opening decision is shared by NV x VW targets; interactions are
// evaluated as the walk meets them, so no list is stored. Accepted cells of at most
// TREE_DIRECT_MAX particles are summed particle by particle (exact, and cheaper).
// With the relative criterion (GADGET's, rel_scale > 0) a cell that passes the
// geometric test is accepted only if its leading error term is small against the
// group's smallest previous acceleration a_min (open_acc: |a| of each particle's last
// evaluation, 0 where there is none yet): G M l^2 / d^4 <= alpha a_min, with
// l = theta r_open (the side plus theta times the centre-of-mass offset) and d the
// distance from the group's box; rel_scale = alpha / theta^2. A group with a lane
// lacking |a| (the first evaluation) takes the geometric test alone.

#ifndef NV
#define NV 2
#endif
#ifndef TREE_DIRECT_MAX
#define TREE_DIRECT_MAX 2
#endif
#define GROUP (NV * VW)
#ifndef TREE_KEY_BITS
#define TREE_KEY_BITS 21
#endif
// Opened internal nodes waiting for their children to be tested: at most 8 per level.
#define TREE_STACK (8 * (TREE_KEY_BITS + 1))
// Float32 partial sums are moved into double after this many interactions.
#define TREE_FLUSH 256

// VW, floatv and friends, gc_load_target() and gc_softened_pair() come from vector_math.cl.

// Sums are kept in the units of 2/r: acceleration x 8, potential x 2 (see TREE_FLUSH).

// One source particle j (sorted index) against every target vector; SELF: test for the self pair.
#define TREE_PARTICLE(j, SELF)                                                                              \
  {                                                                                                         \
    const float4 s = src[j];                                                                                \
    const float hj = src_half_eps[j];                                                                       \
    for (uint v = 0; v < NV; ++v)                                                                           \
      gc_softened_pair(s, hj, xi[v], yi[v], zi[v], hi[v], (SELF) ? ti[v] == (uintv)(j) : (intv)(0), &bx[v], \
                       &by[v], &bz[v], &bp[v]);                                                             \
  }

// Particles [b, e); only the part that can hold a target (the group's own chunk
// [s_min, s_max]) pays for the self-pair test.
#define TREE_PARTICLES(b, e)                                                    \
  {                                                                             \
    const uint b_ = (b), e_ = (e);                                              \
    const uint t0_ = clamp(s_min, b_, e_), t1_ = clamp(s_max + 1, t0_, e_);     \
    for (uint j = b_; j < t0_; ++j) TREE_PARTICLE(j, 0)                         \
    for (uint j = t0_; j < t1_; ++j) TREE_PARTICLE(j, 1)                        \
    for (uint j = t1_; j < e_; ++j) TREE_PARTICLE(j, 0)                         \
  }

// Float32 partial sums into the double totals (undoing the 2/r scaling).
#define TREE_FLUSH_SUMS                                                         \
  for (uint v = 0; v < NV; ++v) {                                               \
    vstorev(vloadv(v, ox) + convert_doublev(0.125f * bx[v]), v, ox);            \
    vstorev(vloadv(v, oy) + convert_doublev(0.125f * by[v]), v, oy);            \
    vstorev(vloadv(v, oz) + convert_doublev(0.125f * bz[v]), v, oz);            \
    vstorev(vloadv(v, opot) + convert_doublev(0.5f * bp[v]), v, opot);          \
    bx[v] = by[v] = bz[v] = bp[v] = 0.0f;                                       \
  }

__kernel void tree_walk(const uint n, __global const uint* group_list, const int use_list,
                        __global const uint* active_flag,
                        __global const float4* src, __global const float* src_half_eps, __global const uint* order,
                        __global const uint8* cell_walk, __global const float8* cell_quad, const float soft_open,
                        __global const float* open_acc, const float rel_scale,
                        __global double4* acc_pot, __global uint4* stats, const uint n_items) {
  const uint item = get_global_id(0);
  if (item >= n_items) return;
  const uint group = use_list ? group_list[item] : item;
  const uint first = group * GROUP;
  const uint count = min((uint)GROUP, n - first);

  float tx[GROUP], ty[GROUP], tz[GROUP], th[GROUP];
  uint tid[GROUP];
  float3 lo = (float3)(INFINITY), hi3 = (float3)(-INFINITY);
  float h_group = 0.0f;
  uint s_min = UINT_MAX, s_max = 0;
  float a_min = INFINITY;
  for (uint l = 0; l < GROUP; ++l) {
    // Lanes past the end repeat the last target; their results are not stored.
    const uint s = first + min(l, count - 1);
    const float4 p = gc_load_target(l, s, src, src_half_eps, tx, ty, tz, th, tid);
    lo = fmin(lo, p.xyz);
    hi3 = fmax(hi3, p.xyz);
    h_group = fmax(h_group, th[l]);
    s_min = min(s_min, s);
    s_max = max(s_max, s);
    if (rel_scale > 0.0f) a_min = fmin(a_min, open_acc[order[s]]);
  }
  // G M l^2 <= rel_bound d^4 accepts a cell; <= 0: the geometric test alone.
  const float rel_bound = rel_scale > 0.0f && a_min > 0.0f ? rel_scale * a_min : 0.0f;
  floatv xi[NV], yi[NV], zi[NV], hi[NV];
  uintv ti[NV];
  floatv bx[NV], by[NV], bz[NV], bp[NV];
  gc_target_vectors(NV, tx, ty, tz, th, tid, xi, yi, zi, hi, ti, bx, by, bz, bp);
  double ox[GROUP], oy[GROUP], oz[GROUP], opot[GROUP];
  for (uint l = 0; l < GROUP; ++l) ox[l] = oy[l] = oz[l] = opot[l] = 0.0;
  const float3 box_centre = 0.5f * (lo + hi3), box_half = 0.5f * (hi3 - lo);
  uint since_flush = 0, n_particles = 0, n_cells = 0;

  // Opened leaves adjacent in key order (the common case) are merged into one range
  // [run_b, run_e) before they are summed: long loops run near the direct kernel's speed.
  uint run_b = 0, run_e = 0;
  // The stack holds opened internal nodes; their children are tested in one loop over
  // contiguous records (independent loads the CPU overlaps).
  uint stack[TREE_STACK];
  uint sp = 0;
  const uint8 root = cell_walk[0];
  if ((root.s7 & 15u) == 0) {
    TREE_PARTICLES(0u, n)
    n_particles += n;
  } else {
    stack[sp++] = 0;
  }
  while (sp > 0) {
    const uint8 parent = cell_walk[stack[--sp]];
    const uint c0 = parent.s6, c1 = c0 + (parent.s7 & 15u);
    for (uint k = c0; k < c1; ++k) {
      // The record's integers stay integers; its floats are reinterpreted (tree_pack).
      const uint8 rec = cell_walk[k];
      const uint start = rec.s6, info = rec.s7;
      const float8 m = (float8)(as_float4(rec.s0123), as_float2(rec.s45), 0.0f, 0.0f);
      const uint nchild = info & 15u, n_in = info >> 4;
      const float3 gap = fmax(fabs(m.s012 - box_centre) - box_half, 0.0f);
      const float d2 = dot(gap, gap);
      const float r_open = m.s5 < 0.0f ? m.s4 : fmax(m.s4, soft_open * (h_group + m.s5));
      const bool far = d2 > r_open * r_open && (rel_bound <= 0.0f || m.s3 * (m.s4 * m.s4) <= rel_bound * (d2 * d2));
      if (far && (nchild > 0 || n_in > TREE_DIRECT_MAX)) {
        // Softened monopole + quadrupole (x = com - target), in the 2/r units:
        // 8a = [M w^3 - 3/8 tr(S) w^5 + 15/32 q w^7] x - 3/4 w^5 S x,
        // 2Phi = -M w + tr(S)/8 w^3 - 3/32 q w^5, with w = 2/r and q = x.S.x.
        const float8 q = cell_quad[k];
        const float tr = q.s0 + q.s1 + q.s2;
        for (uint v = 0; v < NV; ++v) {
          const floatv dx = m.s0 - xi[v], dy = m.s1 - yi[v], dz = m.s2 - zi[v];
          const floatv e2 = fma(hi[v], hi[v] + 2.0f * q.s6, q.s7);
          const floatv r2 = fma(dx, dx, fma(dy, dy, fma(dz, dz, e2)));
          const floatv w = gc_twice_inv_r(r2), w2 = w * w;
          const floatv w3 = w * w2, w5 = w3 * w2;
          const floatv sx = fma(q.s0, dx, fma(q.s3, dy, q.s4 * dz));
          const floatv sy = fma(q.s3, dx, fma(q.s1, dy, q.s5 * dz));
          const floatv sz = fma(q.s4, dx, fma(q.s5, dy, q.s2 * dz));
          const floatv qw2 = fma(dx, sx, fma(dy, sy, dz * sz)) * w2;
          const floatv f = fma(m.s3, w3, w5 * fma(0.46875f, qw2, -0.375f * tr));
          const floatv g = -0.75f * w5;
          bx[v] = fma(f, dx, fma(g, sx, bx[v]));
          by[v] = fma(f, dy, fma(g, sy, by[v]));
          bz[v] = fma(f, dz, fma(g, sz, bz[v]));
          bp[v] += fma(-m.s3, w, w3 * fma(-0.09375f, qw2, 0.125f * tr));
        }
        ++n_cells;
        ++since_flush;
      } else if (nchild == 0) {
        if (start != run_e) {
          TREE_PARTICLES(run_b, run_e)
          run_b = start;
        }
        run_e = start + n_in;
        n_particles += n_in;
        since_flush += n_in;
      } else {
        stack[sp++] = k;
      }
    }
    if (since_flush >= TREE_FLUSH) {
      TREE_FLUSH_SUMS
      since_flush = 0;
    }
  }
  TREE_PARTICLES(run_b, run_e)
  TREE_FLUSH_SUMS
  uint stored = 0;
  for (uint l = 0; l < count; ++l) {
    if (use_list && !active_flag[first + l]) continue;
    acc_pot[order[first + l]] = (double4)(ox[l], oy[l], oz[l], opot[l]);
    ++stored;
  }
  stats[item] = (uint4)(n_particles, n_cells, stored, 0);
}
