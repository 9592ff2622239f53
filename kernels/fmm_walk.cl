// The cell-cell solver: a dual tree walk, one tree level per launch, with local Taylor
// expansions passed down the tree (falcON, PKDGRAV, GADGET-4's FMM). Expansions are kept
// in double; M2L runs on float lanes of source cells (fmm_expansion.cl), particle pairs
// on float target vectors (vector_math.cl).
//
// Every node T (a target cell) inherits its parent's local expansion (an internal T moves
// it to its centre of mass; a leaf evaluates the parent's at its targets) and its parent's
// list of pending source cells. Each pending source S, and its descendants as S is split,
// is either
//  - accepted (|com_T - com_S| > (b_T + b_S) / theta, and the nearest target farther than
//    soft_open (h_T + h_S) from com_S; at an internal T also b_T / d <= target_theta
//    (M_T / M_S)^(1/5), fmm_accept): at an internal T its multipoles go into T's
//    expansion (M2L); at a leaf they are evaluated at each target (M2P). The pair
//    softening enters the expansion, so T keeps one expansion per softening its targets
//    have: two slots, for h_max and h_min (a GC's stars inside a subhalo's DM: every cell
//    there holds both). A cell with a third softening (custom set-ups only) accepts
//    nothing into an expansion and defers its sources to its leaves' M2P;
//  - deferred to T's children (T internal, S a leaf or not larger than T);
//  - split (S larger than T, or T a leaf);
//  - summed particle by particle with the exact pair softening (both leaves).
// b is the largest particle distance from the centre of mass (fmm_cells), h the
// half-softening. A target's force depends only on the nodes above it, so an active
// subset, which runs only the nodes holding active particles, gets bitwise the forces
// of a full evaluation. The walk tests acceptance on float records (com, G M, b, h_max,
// h_min, E: one cache line per source) and reads a source's node only when it opens it.

#ifndef TREE_KEY_BITS
#define TREE_KEY_BITS 21
#endif
#define FMM_STACK (8 * (TREE_KEY_BITS + 1))
// Targets summed at once in a leaf (a leaf at the deepest level may hold more).
#ifndef FMM_CHUNK
#define FMM_CHUNK 16
#endif

// Per node: cell = (com, G M), quad = (G S, <h>, <h^2>), oct = -G O (the third moments
// O_n = sum m d^n about the centre of mass, |n| = 3, in fmm_src_n's order from entry 7),
// size = (b, h_max, h_min, E), with b the largest particle distance from the centre of
// mass and E = 1 when the node's softenings take at most two values (it can hold
// expansions); <h>, <h^2> are mass-weighted means of the half-softening h = eps/2, so
// that sum m (h_t + h_j)^2 / M = h_t^2 + 2 h_t <h> + <h^2>; the second moments are kept
// in full (not traceless): with Plummer softening the trace contributes at order e^2.
// The moments and the walk's records in one pass (the tree solver's tree_moments
// computes the same moments in its own units), one level per launch from the deepest:
// leaves from their particles (the float sources, summed in double, weighted by G m),
// internal nodes from their children (parallel axes), so a pass costs O(nodes + N).
__kernel void fmm_cells(const uint first, const uint count, __global const uint4* node,
                        __global const float4* src, __global const float* src_half_eps,
                        __global double4* cell, __global double8* quad, __global double16* oct,
                        __global double4* size, __global uint* parent, __global float8* rec,
                        __global float8* quad_f) {
  const uint j = get_global_id(0);
  if (j >= count) return;
  const uint k = first + j;
  const uint4 nd = node[k];
  const uint nchild = nd.w >> 8;
  double gm = 0.0, b = 0.0, lo = INFINITY, hi = 0.0;
  double3 gmx = (double3)(0.0), c;
  double8 s = (double8)(0.0);  // (G S, sum G m h, sum G m h^2)
  double16 o = (double16)(0.0);  // -G O
  bool two_valued = true;
  if (nchild == 0) {
    for (uint i = nd.x; i < nd.x + nd.y; ++i) {
      const double4 p = convert_double4(src[i]);
      gm += p.w;
      gmx += p.w * p.xyz;
    }
    c = gm > 0.0 ? gmx / gm : convert_double3(src[nd.x].xyz);
    for (uint i = nd.x; i < nd.x + nd.y; ++i) {
      const double4 p = convert_double4(src[i]);
      const double3 d = p.xyz - c;
      const double h = src_half_eps[i];
      s += p.w * (double8)(d.x * d.x, d.y * d.y, d.z * d.z, d.x * d.y, d.x * d.z, d.y * d.z, h, h * h);
      b = fmax(b, length(d));
      lo = fmin(lo, h);
      hi = fmax(hi, h);
      if (FMM_SOURCE_ORDER == 3) {
        const double mx = p.w * d.x, my = p.w * d.y, mz = p.w * d.z;
        o.s0 -= mx * d.x * d.x;
        o.s1 -= my * d.y * d.y;
        o.s2 -= mz * d.z * d.z;
        o.s3 -= mx * d.x * d.y;
        o.s4 -= mx * d.x * d.z;
        o.s5 -= mx * d.y * d.y;
        o.s6 -= my * d.y * d.z;
        o.s7 -= mx * d.z * d.z;
        o.s8 -= my * d.z * d.z;
        o.s9 -= mx * d.y * d.z;
      }
    }
    for (uint i = nd.x; i < nd.x + nd.y && two_valued; ++i)
      two_valued = src_half_eps[i] == lo || src_half_eps[i] == hi;
  } else {
    for (uint ch = nd.z; ch < nd.z + nchild; ++ch) {
      const double4 cc = cell[ch];
      gm += cc.w;
      gmx += cc.w * cc.xyz;
      const double4 sc = size[ch];
      lo = fmin(lo, sc.z);
      hi = fmax(hi, sc.y);
    }
    c = gm > 0.0 ? gmx / gm : cell[nd.z].xyz;
    for (uint ch = nd.z; ch < nd.z + nchild; ++ch) {
      const double4 cc = cell[ch];
      const double8 q = quad[ch];
      const double4 sc = size[ch];
      const double3 d = cc.xyz - c;
      // Parallel axes; the softening means go back to mass-weighted sums.
      s += (double8)(q.s0123, q.s45, 0.0, 0.0) +
           cc.w * (double8)(d.x * d.x, d.y * d.y, d.z * d.z, d.x * d.y, d.x * d.z, d.y * d.z, q.s6, q.s7);
      b = fmax(b, length(d) + sc.x);
      two_valued = two_valued && sc.w != 0.0 && (sc.y == lo || sc.y == hi) && (sc.z == lo || sc.z == hi);
      if (FMM_SOURCE_ORDER == 3) {
        // O = sum over children of O_c + (d_i S_jk + d_j S_ik + d_k S_ij) + M d_i d_j d_k,
        // d = com_c - com (the children's first moments about their own com vanish);
        // in the stored units: oct_c = -G O_c, quad_c = G S_c, cell_c.w = G M_c.
        const double g = cc.w;
        double16 t = (double16)(0.0);
        t.s0 = 3.0 * d.x * q.s0 + g * d.x * d.x * d.x;
        t.s1 = 3.0 * d.y * q.s1 + g * d.y * d.y * d.y;
        t.s2 = 3.0 * d.z * q.s2 + g * d.z * d.z * d.z;
        t.s3 = 2.0 * d.x * q.s3 + d.y * q.s0 + g * d.x * d.x * d.y;
        t.s4 = 2.0 * d.x * q.s4 + d.z * q.s0 + g * d.x * d.x * d.z;
        t.s5 = d.x * q.s1 + 2.0 * d.y * q.s3 + g * d.x * d.y * d.y;
        t.s6 = 2.0 * d.y * q.s5 + d.z * q.s1 + g * d.y * d.y * d.z;
        t.s7 = d.x * q.s2 + 2.0 * d.z * q.s4 + g * d.x * d.z * d.z;
        t.s8 = d.y * q.s2 + 2.0 * d.z * q.s5 + g * d.y * d.z * d.z;
        t.s9 = d.x * q.s5 + d.y * q.s4 + d.z * q.s3 + g * d.x * d.y * d.z;
        o += oct[ch] - t;
      }
    }
  }
  // A massless node: its softening's extremes stand in for the means.
  s.s67 = gm > 0.0 ? s.s67 / gm : (double2)(hi, hi * hi);
  cell[k] = (double4)(c, gm);
  quad[k] = s;
  if (FMM_SOURCE_ORDER == 3) oct[k] = o;  // (unread with quadrupole sources)
  size[k] = (double4)(b, hi, lo, two_valued ? 1.0 : 0.0);
  rec[k] = (float8)((float)c.x, (float)c.y, (float)c.z, (float)gm, (float)b, (float)hi, (float)lo,
                    two_valued ? 1.0f : 0.0f);
  quad_f[k] = convert_float8(s);
  for (uint ch = nd.z; ch < nd.z + nchild; ++ch) parent[ch] = k;
  if (k == 0) parent[0] = 0;
}

// active[k] = 1 when node k holds an active particle (prefix: exclusive scan of the flags).
__kernel void fmm_mark_nodes(const uint n_nodes, const uint n, __global const uint4* node,
                             __global const uint* prefix, __global const uint* total, __global uint* active) {
  const uint k = get_global_id(0);
  if (k >= n_nodes) return;
  const uint4 nd = node[k];
  const uint end = nd.x + nd.y;
  const uint after = end < n ? prefix[end] : *total;
  active[k] = after > prefix[nd.x];
}

// Source S is accepted by target T when d > (b_T + b_S) / theta (falcON's criterion) and
// the nearest target is farther than soft_open (h_T + h_S) from com_S. A local expansion
// (inv_target_theta > 0: internal T) also needs b_T / d <= target_theta (M_T / M_S)^(1/5):
// its truncation at the targets, ~(b_T / d)^order of the source's pull, does not shrink
// with b_S, and it matters in proportion to that pull against the target's own force,
// whose scale in a self-gravitating body is set by the mass around it, ~G M_T / b_T^2.
// So a source of the target cell's own mass takes target_theta, a lighter one more, a
// heavier one less: large sparse cells in a halo's outskirts, whose force is the massive
// compact centre's, keep a tight limit (they set the 99th percentile under a plain
// b_T / d <= target_theta), while dense cells expand their many light neighbours. On
// bench tree's cusp body at theta 1.0 this took M2P per particle 102 -> 65 at lower
// errors (median 1.16e-3 -> 1.02e-3, p99 8.0e-3 -> 6.4e-3: the plain limit 0.5 against
// this one at 0.7); exponents 1/4-1/7 gave the same M2P, 1/5 the lowest errors.
// Compared squared: (b_T / (target_theta d))^10 (M_S / M_T)^2 <= 1; a massless target
// cell expands nothing (its sources go to its leaves' M2P).
inline bool fmm_accept(const float8 rt, const float8 rs, const float inv_theta, const float inv_target_theta,
                       const float soft_open) {
  const float3 r = rt.s012 - rs.s012;
  const float d2 = dot(r, r);
  const float reach = fmax((rt.s4 + rs.s4) * inv_theta, rt.s4 + soft_open * (rt.s5 + rs.s5));
  if (!(d2 > reach * reach)) return false;
  if (inv_target_theta == 0.0f) return true;
  const float u = rt.s4 * rt.s4 * (inv_target_theta * inv_target_theta) / d2, u2 = u * u;
  const float m = rs.s3 / rt.s3;
  return u2 * u2 * u * m * m <= 1.0f;
}

inline void fmm_source_terms(const double4 c, const double8 q, const double16 o, double* Q) {
  Q[0] = c.w;
  Q[1] = q.s0;
  Q[2] = q.s1;
  Q[3] = q.s2;
  Q[4] = q.s3;
  Q[5] = q.s4;
  Q[6] = q.s5;
  if (FMM_SRC_TERMS == 17) {
    Q[7] = o.s0;
    Q[8] = o.s1;
    Q[9] = o.s2;
    Q[10] = o.s3;
    Q[11] = o.s4;
    Q[12] = o.s5;
    Q[13] = o.s6;
    Q[14] = o.s7;
    Q[15] = o.s8;
    Q[16] = o.s9;
  }
}

// Accepted source cells wait here until they fill the float lanes (fmm_m2l_lanes);
// L holds the lanes' sums for the target's slots: slot 0 for its targets of
// half-softening h_max, slot 1 (L + FMM_NL) for those of h_min.
typedef struct {
  float x[FMM_LANES], y[FMM_LANES], z[FMM_LANES], h1[FMM_LANES], h2[FMM_LANES], q[FMM_SRC_TERMS][FMM_LANES];
  uint n;
  fmm_vec L[2 * FMM_NL];
} fmm_m2l_batch;

inline void fmm_batch_begin(fmm_m2l_batch* b) {
  b->n = 0;
  for (int k = 0; k < 2 * FMM_NL; ++k) b->L[k] = 0.0f;
}

// The waiting sources into the target's slots (size st); empty lanes hold no mass.
__attribute__((noinline)) void fmm_batch_flush(fmm_m2l_batch* b, const double4 st) {
  if (b->n == 0) return;
  for (uint l = b->n; l < FMM_LANES; ++l) {
    b->x[l] = 1.0f;
    b->y[l] = b->z[l] = b->h1[l] = b->h2[l] = 0.0f;
    for (int k = 0; k < FMM_SRC_TERMS; ++k) b->q[k][l] = 0.0f;
  }
  fmm_vec Q[FMM_SRC_TERMS];
  for (int k = 0; k < FMM_SRC_TERMS; ++k) Q[k] = FMM_VLOAD(b->q[k]);
  const fmm_vec x = FMM_VLOAD(b->x), y = FMM_VLOAD(b->y), z = FMM_VLOAD(b->z);
  const fmm_vec h1 = FMM_VLOAD(b->h1), h2 = FMM_VLOAD(b->h2);
  const int slots = st.z == st.y ? 1 : 2;
  for (int slot = 0; slot < slots; ++slot) {
    // e^2 of a target with half-softening h: sum m (h + h_j)^2 / M.
    const float h = slot == 0 ? (float)st.y : (float)st.z;
    fmm_m2l_lanes(x, y, z, h * h + 2.0f * h * h1 + h2, Q, b->L + slot * FMM_NL);
  }
  b->n = 0;
}

// Source cell (c, q, o) into target cell (ct, st)'s expansions. Returns the M2L count.
inline uint fmm_batch_push(fmm_m2l_batch* b, const double4 ct, const double4 st, const double4 c, const double8 q,
                           const double16 o) {
  const uint l = b->n++;
  b->x[l] = (float)(ct.x - c.x);
  b->y[l] = (float)(ct.y - c.y);
  b->z[l] = (float)(ct.z - c.z);
  b->h1[l] = (float)q.s6;
  b->h2[l] = (float)q.s7;
  double Q[17];
  fmm_source_terms(c, q, o, Q);
  for (int k = 0; k < FMM_SRC_TERMS; ++k) b->q[k][l] = (float)Q[k];
  if (b->n == FMM_LANES) fmm_batch_flush(b, st);
  return st.z == st.y ? 1 : 2;
}

// The last sources, and the lanes' sums added to the double expansions L (in a fixed
// order: a subset's forces stay bitwise those of a full evaluation).
inline void fmm_batch_finish(fmm_m2l_batch* b, const double4 st, double* L) {
  fmm_batch_flush(b, st);
  for (int k = 0; k < 2 * FMM_NL; ++k) {
    float lanes[FMM_LANES];
    FMM_VSTORE(b->L[k], lanes);
    double sum = 0.0;
    for (int l = 0; l < FMM_LANES; ++l) sum += lanes[l];
    L[k] += sum;
  }
}

// The slot of a node (size st) that serves targets of half-softening h.
inline int fmm_slot(const double4 st, const double h) { return h == st.y ? 0 : 1; }

// The depth-first walk over a target's pending sources and the descendants it splits,
// shared by internal cells and leaves: each pending source in turn, its split children
// before the next one.
typedef struct {
  uint stack[FMM_STACK];
  uint sp, next;
} fmm_source_walk;

inline fmm_source_walk fmm_walk_begin(void) {
  fmm_source_walk w;
  w.sp = 0;
  w.next = 0;
  return w;
}

// The next source to test into *s, or false when the walk is done.
inline bool fmm_walk_next(fmm_source_walk* w, __global const uint* pending, const uint n_pending, uint* s) {
  if (w->sp == 0) {
    if (w->next == n_pending) return false;
    w->stack[w->sp++] = pending[w->next++];
  }
  *s = w->stack[--w->sp];
  return true;
}

// Source node nd is split: its children are tested next.
inline void fmm_walk_split(fmm_source_walk* w, const uint4 nd) {
  for (uint c = nd.z; c < nd.z + (nd.w >> 8); ++c) w->stack[w->sp++] = c;
}

// Sources an internal cell defers, kept in private memory while it walks: one walk
// both sums and lists them (a cell deferring more walks again to write the rest).
#ifndef FMM_DEFER_CAP
#define FMM_DEFER_CAP 256
#endif

// An internal target cell's walk over its pending sources. With sum, the accepted ones
// go into L (both slots) and the deferred ones into kept (the first FMM_DEFER_CAP);
// without, the deferred ones are written to out (and nothing is summed). Returns the
// number deferred; the order is the walk's either way.
inline uint fmm_internal_pass(const bool sum, const uint t, const double4 ct, const double4 st, const float8 rt,
                              __global const uint* pending, const uint n_pending, __global const uint4* node,
                              __global const double4* cell, __global const double8* quad,
                              __global const double16* oct, __global const float8* rec, const float inv_theta,
                              const float inv_target_theta, const float soft_open, double* L, uint* kept,
                              __global uint* out, uint* m2l) {
  const bool expandable = st.w != 0.0;
  uint deferred = 0;
  fmm_m2l_batch batch;
  fmm_batch_begin(&batch);
  fmm_source_walk walk = fmm_walk_begin();
  uint s;
  while (fmm_walk_next(&walk, pending, n_pending, &s)) {
    const float8 rs = rec[s];
    if (expandable && fmm_accept(rt, rs, inv_theta, inv_target_theta, soft_open)) {
      if (sum)
        *m2l += fmm_batch_push(&batch, ct, st, cell[s], quad[s], FMM_SOURCE_ORDER == 3 ? oct[s] : (double16)(0.0));
      continue;
    }
    const uint4 nd = node[s];
    if ((nd.w >> 8) == 0 || rs.s4 <= rt.s4) {
      if (!sum) out[deferred] = s;
      else if (deferred < FMM_DEFER_CAP) kept[deferred] = s;
      ++deferred;
    } else {
      fmm_walk_split(&walk, nd);
    }
  }
  if (sum) fmm_batch_finish(&batch, st, L);
  return deferred;
}

// Target vectors of a leaf chunk, for the particle pairs (VW lanes, vector_math.cl).
#define FMM_TV ((FMM_CHUNK + VW - 1) / VW)
// Source particles summed in float between moves of the sums into double.
#define FMM_P2P_FLUSH 128

// The chunk's float pair sums (in gc_softened_pair's units of 2/r) into acc, then zeroed.
inline void fmm_p2p_flush(floatv* bx, floatv* by, floatv* bz, floatv* bp, const uint nt, double4* acc) {
  for (uint v = 0; v < FMM_TV; ++v) {
    float lx[VW], ly[VW], lz[VW], lp[VW];
    vstorev(bx[v], 0, lx);
    vstorev(by[v], 0, ly);
    vstorev(bz[v], 0, lz);
    vstorev(bp[v], 0, lp);
    for (uint l = 0; l < VW && v * VW + l < nt; ++l)
      acc[v * VW + l] += (double4)(0.125 * lx[l], 0.125 * ly[l], 0.125 * lz[l], 0.5 * lp[l]);
    bx[v] = by[v] = bz[v] = bp[v] = 0.0f;
  }
}

// Source cell (c = rec: (com, G M, ...), q = (G S, <h>, <h^2>)) at the chunk's target vectors:
// the softened monopole + quadrupole of tree_walk.cl's cells, in gc_softened_pair's units
// (8 a and 2 Phi, with w = 2/r and Q = x.S.x, x = com - target):
// 8a = [M w^3 - 3/8 tr(S) w^5 + 15/32 Q w^7] x - 3/4 w^5 S x, 2Phi = -M w + tr(S)/8 w^3 - 3/32 Q w^5.
// With octupole sources (o = -G O, fmm_cells' order) it adds, with X = target - com,
// f = 1/r, P = O:XXX, u_i = O_ijk X_j X_k, t_k = O_iik:
// Phi_3 = G/6 [9 t.X f^5 - 15 P f^7], a_3 = -G/6 [9 t f^5 - 45 (u + (t.X) X) f^7 + 105 P X f^9].
inline void fmm_m2p(const float8 c, const float8 q, const double16 o, const floatv xi, const floatv yi,
                    const floatv zi, const floatv hi, floatv* bx, floatv* by, floatv* bz, floatv* bp) {
  const float cx = c.s0, cy = c.s1, cz = c.s2, gm = c.s3;
  const float s0 = q.s0, s1 = q.s1, s2 = q.s2, s3 = q.s3, s4 = q.s4, s5 = q.s5, h1 = q.s6, h2 = q.s7;
  const float tr = s0 + s1 + s2;
  const floatv dx = cx - xi, dy = cy - yi, dz = cz - zi;
  const floatv e2 = fma(hi, hi + 2.0f * h1, h2);
  const floatv r2 = fma(dx, dx, fma(dy, dy, fma(dz, dz, e2)));
  const floatv w = gc_twice_inv_r(r2), w2 = w * w;
  const floatv w3 = w * w2, w5 = w3 * w2;
  const floatv sx = fma(s0, dx, fma(s3, dy, s4 * dz));
  const floatv sy = fma(s3, dx, fma(s1, dy, s5 * dz));
  const floatv sz = fma(s4, dx, fma(s5, dy, s2 * dz));
  const floatv qw2 = fma(dx, sx, fma(dy, sy, dz * sz)) * w2;
  const floatv f = fma(gm, w3, w5 * fma(0.46875f, qw2, -0.375f * tr));
  const floatv g = -0.75f * w5;
  *bx = fma(f, dx, fma(g, sx, *bx));
  *by = fma(f, dy, fma(g, sy, *by));
  *bz = fma(f, dz, fma(g, sz, *bz));
  *bp += fma(-gm, w, w3 * fma(-0.09375f, qw2, 0.125f * tr));
  if (FMM_SOURCE_ORDER == 3) {
    // G O in fmm_src_n's order: xxx, yyy, zzz, xxy, xxz, xyy, yyz, xzz, yzz, xyz.
    const float o_xxx = (float)-o.s0, o_yyy = (float)-o.s1, o_zzz = (float)-o.s2, o_xxy = (float)-o.s3,
                o_xxz = (float)-o.s4, o_xyy = (float)-o.s5, o_yyz = (float)-o.s6, o_xzz = (float)-o.s7,
                o_yzz = (float)-o.s8, o_xyz = (float)-o.s9;
    const float t_x = o_xxx + o_xyy + o_xzz, t_y = o_xxy + o_yyy + o_yzz, t_z = o_xxz + o_yyz + o_zzz;
    // In the 2/r units (w = 2f): 8 a_3 and 2 Phi_3, with X = -(dx, dy, dz).
    const floatv X = -dx, Y = -dy, Z = -dz;
    const floatv ux = fma(o_xxx, X * X, fma(2.0f * o_xxy, X * Y, fma(2.0f * o_xxz, X * Z, fma(o_xyy, Y * Y,
                      fma(2.0f * o_xyz, Y * Z, o_xzz * Z * Z)))));
    const floatv uy = fma(o_xxy, X * X, fma(2.0f * o_xyy, X * Y, fma(2.0f * o_xyz, X * Z, fma(o_yyy, Y * Y,
                      fma(2.0f * o_yyz, Y * Z, o_yzz * Z * Z)))));
    const floatv uz = fma(o_xxz, X * X, fma(2.0f * o_xyz, X * Y, fma(2.0f * o_xzz, X * Z, fma(o_yyz, Y * Y,
                      fma(2.0f * o_yzz, Y * Z, o_zzz * Z * Z)))));
    const floatv P = fma(ux, X, fma(uy, Y, uz * Z));
    const floatv tX = fma(t_x, X, fma(t_y, Y, t_z * Z));
    const floatv f2 = 0.25f * w2, f5 = 0.5f * w * f2 * f2, f7 = f5 * f2, f9 = f7 * f2;
    // a_3 = -G/6 [9 t f^5 - 45 (u + tX X) f^7 + 105 P X f^9]; the sums hold 8 a and 2 Phi.
    const floatv c7 = -45.0f * f7, c9 = 105.0f * P * f9 - 45.0f * tX * f7;
    const float k = -8.0f / 6.0f;
    *bx = fma(k, fma(9.0f * t_x, f5, fma(c7, ux, c9 * X)), *bx);
    *by = fma(k, fma(9.0f * t_y, f5, fma(c7, uy, c9 * Y)), *by);
    *bz = fma(k, fma(9.0f * t_z, f5, fma(c7, uz, c9 * Z)), *bz);
    *bp += (2.0f / 6.0f) * fma(9.0f * tX, f5, -15.0f * P * f7);
  }
}

// Accepted sources are gathered and evaluated in batches, target vector by target
// vector over the batch: one vector's sums stay in registers (all of a chunk's would
// spill).
#define FMM_M2P_BATCH 16
inline void fmm_m2p_batch(const uint* batch, const uint n_batch, __global const float8* rec,
                          __global const float8* quad_f, __global const double16* oct, const uint n_vectors,
                          const floatv* xi, const floatv* yi, const floatv* zi, const floatv* hi, floatv* bx,
                          floatv* by, floatv* bz, floatv* bp) {
  for (uint v = 0; v < n_vectors; ++v) {
    floatv ax = bx[v], ay = by[v], az = bz[v], ap = bp[v];
    const floatv x = xi[v], y = yi[v], z = zi[v], h = hi[v];
    for (uint k = 0; k < n_batch; ++k) {
      const uint s = batch[k];
      fmm_m2p(rec[s], quad_f[s], FMM_SOURCE_ORDER == 3 ? oct[s] : (double16)(0.0), x, y, z, h, &ax, &ay, &az, &ap);
    }
    bx[v] = ax;
    by[v] = ay;
    bz[v] = az;
    bp[v] = ap;
  }
}

// A source leaf's particles, target vector by target vector (as fmm_m2p_batch); only the
// target leaf itself (self) holds the self pairs.
inline void fmm_p2p_leaf(const uint4 ns, const bool self, __global const float4* src,
                         __global const float* src_half_eps, const uint n_vectors, const floatv* xi, const floatv* yi,
                         const floatv* zi, const floatv* hi, const uintv* ti, floatv* bx, floatv* by, floatv* bz,
                         floatv* bp) {
  for (uint v = 0; v < n_vectors; ++v) {
    floatv ax = bx[v], ay = by[v], az = bz[v], ap = bp[v];
    const floatv x = xi[v], y = yi[v], z = zi[v], h = hi[v];
    if (self) {
      const uintv id = ti[v];
      for (uint j = ns.x; j < ns.x + ns.y; ++j)
        gc_softened_pair(src[j], src_half_eps[j], x, y, z, h, id == (uintv)(j), &ax, &ay, &az, &ap);
    } else {
      for (uint j = ns.x; j < ns.x + ns.y; ++j)
        gc_softened_pair(src[j], src_half_eps[j], x, y, z, h, (intv)(0), &ax, &ay, &az, &ap);
    }
    bx[v] = ax;
    by[v] = ay;
    bz[v] = az;
    bp[v] = ap;
  }
}

__kernel void fmm_level(const uint level, const uint first, const uint count, __global const uint4* node,
                        __global const uint* parent, __global const double4* cell, __global const double8* quad,
                        __global const double16* oct,
                        __global const double4* size, __global const uint* node_active, __global double* expansion,
                        __global uint2* node_list, __global const uint* items_in, const uint items_in_cap,
                        __global uint* items_out, const uint items_cap, __global uint* items_used,
                        const double inv_theta,
                        const double inv_target_theta,
                        const double soft_open, const double G, __global const float4* src,
                        __global const float* src_half_eps, __global const uint* order,
                        __global const uint* active_flag, const int use_active, __global double4* acc_pot,
                        __global uint4* stats, __global const float8* rec, __global const float8* quad_f) {
  const uint j = get_global_id(0);
  if (j >= count) return;
  const uint t = first + j;
  if (!node_active[t]) return;
  const uint4 nd = node[t];
  const double4 ct = cell[t], st = size[t];
  const float8 rt = rec[t];
  const float inv_theta_f = (float)inv_theta, inv_target_theta_f = (float)inv_target_theta,
              soft_open_f = (float)soft_open;
  // The parent's expansion and pending sources; the root's pending list is the root
  // itself (items_in[0] = 0 at level 0). Each slot of an internal T continues the
  // parent's slot of the same softening (a parent with a third softening holds zeros in
  // both). A leaf adds nothing to the expansion, so it evaluates the parent's at its
  // targets itself (L2P about the parent's centre) rather than moving it (L2L: the same
  // polynomial, ~1e3 double operations per slot).
  const uint nchild = nd.w >> 8;
  double L[2 * FMM_NL];  // (an internal T's only)
  if (nchild > 0)
    for (int k = 0; k < 2 * FMM_NL; ++k) L[k] = 0.0;
  __global const uint* pending = items_in;
  uint n_pending = 1;
  const uint up = level > 0 ? parent[t] : t;
  if (level > 0) {
    const double4 sp = size[up];
    const int slots = st.w == 0.0 || nchild == 0 ? 0 : st.y == st.z ? 1 : 2;
    for (int slot = 0; slot < slots && sp.w != 0.0; ++slot) {
      double Lp[FMM_NL];
      const size_t from = ((size_t)up * 2 + fmm_slot(sp, slot == 0 ? st.y : st.z)) * FMM_NL;
      for (int k = 0; k < FMM_NL; ++k) Lp[k] = expansion[from + k];
      fmm_l2l(Lp, ct.xyz - cell[up].xyz, L + slot * FMM_NL);
    }
    // A parent whose list overflowed wrote none: the host runs the walk again.
    const uint2 pl = node_list[up];
    pending = items_in + pl.x;
    n_pending = pl.x + pl.y <= items_in_cap ? pl.y : 0;
  }
  uint m2l = 0, m2p = 0, p2p = 0, stored = 0;
  if (nchild > 0) {
    // The deferred sources: listed while summing, then copied into space reserved for
    // them (the host grows the lists and runs the walk again when one overflows).
    uint kept[FMM_DEFER_CAP];
    const uint n_def = fmm_internal_pass(true, t, ct, st, rt, pending, n_pending, node, cell, quad, oct, rec,
                                         inv_theta_f, inv_target_theta_f, soft_open_f, L, kept, items_out, &m2l);
    const uint offset = atomic_add(items_used + level, n_def);
    if (offset + n_def <= items_cap) {
      if (n_def <= FMM_DEFER_CAP) {
        for (uint k = 0; k < n_def; ++k) items_out[offset + k] = kept[k];
      } else {
        uint unused = 0;
        fmm_internal_pass(false, t, ct, st, rt, pending, n_pending, node, cell, quad, oct, rec, inv_theta_f,
                          inv_target_theta_f, soft_open_f, L, kept, items_out + offset, &unused);
      }
    }
    node_list[t] = (uint2)(offset, n_def);
    for (int k = 0; k < 2 * FMM_NL; ++k) expansion[(size_t)t * 2 * FMM_NL + k] = L[k];
    stats[t] = (uint4)(0, m2l, 0, 0);
    return;
  }

  // A leaf: its active targets in chunks, each with its own walk; L came from above.
  uint next = nd.x;
  const uint end = nd.x + nd.y;
  for (int chunk = 0; next < end; ++chunk) {
    uint tg[FMM_CHUNK];
    uint nt = 0;
    while (next < end && nt < FMM_CHUNK) {
      if (!use_active || active_flag[next]) tg[nt++] = next;
      ++next;
    }
    if (nt == 0) break;  // (the first chunk of an active leaf always holds a target)
    double4 acc[FMM_CHUNK];
    for (uint l = 0; l < nt; ++l) acc[l] = (double4)(0.0);
    // The targets again as float lanes for the particle pairs (lanes past nt repeat the
    // last target; their sums are dropped).
    float tx[FMM_TV * VW], ty[FMM_TV * VW], tz[FMM_TV * VW], th[FMM_TV * VW];
    uint tid[FMM_TV * VW];
    for (uint l = 0; l < FMM_TV * VW; ++l)
      gc_load_target(l, tg[min(l, nt - 1)], src, src_half_eps, tx, ty, tz, th, tid);
    floatv xi[FMM_TV], yi[FMM_TV], zi[FMM_TV], hi[FMM_TV], bx[FMM_TV], by[FMM_TV], bz[FMM_TV], bp[FMM_TV];
    uintv ti[FMM_TV];
    gc_target_vectors(FMM_TV, tx, ty, tz, th, tid, xi, yi, zi, hi, ti, bx, by, bz, bp);
    const uint n_vectors = (nt + VW - 1) / VW;
    uint since_flush = 0;
    uint batch[FMM_M2P_BATCH];
    uint n_batch = 0;
    fmm_source_walk walk = fmm_walk_begin();
    uint s;
    while (fmm_walk_next(&walk, pending, n_pending, &s)) {
      const float8 rs = rec[s];
      // (No target condition: M2P has no expansion on the targets' side.)
      if (fmm_accept(rt, rs, inv_theta_f, 0.0f, soft_open_f)) {
        // At a leaf a source is evaluated at each target (M2P), not expanded: it costs
        // ~5 flops per target and lane against ~200 per source and lane for an M2L, it
        // is exact in each target's own softening, and it has no truncation on the
        // targets' side, whose worst case (theta^(order+1)) set the 99th percentile.
        batch[n_batch++] = s;
        m2p += nt;
        if (n_batch == FMM_M2P_BATCH) {
          fmm_m2p_batch(batch, n_batch, rec, quad_f, oct, n_vectors, xi, yi, zi, hi, bx, by, bz, bp);
          n_batch = 0;
        }
        ++since_flush;
        continue;
      }
      const uint4 ns = node[s];
      if ((ns.w >> 8) > 0) {
        fmm_walk_split(&walk, ns);
      } else {
        fmm_p2p_leaf(ns, s == t, src, src_half_eps, n_vectors, xi, yi, zi, hi, ti, bx, by, bz, bp);
        p2p += ns.y * nt;
        since_flush += ns.y;
      }
      if (since_flush >= FMM_P2P_FLUSH) {
        fmm_m2p_batch(batch, n_batch, rec, quad_f, oct, n_vectors, xi, yi, zi, hi, bx, by, bz, bp);
        n_batch = 0;
        fmm_p2p_flush(bx, by, bz, bp, nt, acc);
        since_flush = 0;
      }
    }
    fmm_m2p_batch(batch, n_batch, rec, quad_f, oct, n_vectors, xi, yi, zi, hi, bx, by, bz, bp);
    fmm_p2p_flush(bx, by, bz, bp, nt, acc);
    // The parent's expansion at the target vectors, each from the slot of its softening
    // (a parent with a third softening holds none; the root leaf has no parent).
    const double4 sp = size[up];
    if (level > 0 && sp.w != 0.0) {
      const double4 cp = cell[up];
      const float cx = (float)cp.x, cy = (float)cp.y, cz = (float)cp.z, h_max = (float)sp.y;
      float Lf[2 * FMM_NL];  // converted once for all the leaf's vectors
      for (int k = 0; k < 2 * FMM_NL; ++k) Lf[k] = (float)expansion[(size_t)up * 2 * FMM_NL + k];
      #pragma unroll
      for (uint v = 0; v < FMM_TV; ++v) {
        if (v >= n_vectors) continue;
        floatv ax, ay, az, ph;
        fmm_l2p_vectors(Lf, hi[v] != h_max, xi[v] - cx, yi[v] - cy, zi[v] - cz, &ax, &ay, &az, &ph);
        float lx[VW], ly[VW], lz[VW], lp[VW];
        vstorev(ax, 0, lx);
        vstorev(ay, 0, ly);
        vstorev(az, 0, lz);
        vstorev(ph, 0, lp);
        for (uint l = 0; l < VW && v * VW + l < nt; ++l) acc[v * VW + l] += (double4)(lx[l], ly[l], lz[l], lp[l]);
      }
    }
    for (uint l = 0; l < nt; ++l) acc_pot[order[tg[l]]] = acc[l];
    stored += nt;
  }
  stats[t] = (uint4)(p2p, m2l, m2p, stored);
}
