// The cell-cell solver: a dual tree walk, one tree level per launch, with local Taylor
// expansions passed down the tree (falcON, PKDGRAV, GADGET-4's FMM), in double.
//
// Every node T (a target cell) inherits its parent's local expansion (moved to T's centre
// of mass) and its parent's list of pending source cells. Each pending source S, and its
// descendants as S is split, is either
//  - accepted (|com_T - com_S| > (b_T + b_S) / theta, and the nearest target farther than
//    soft_open (h_T + h_S) from com_S): its monopole + quadrupole go into T's expansion
//    (M2L). The pair softening enters the expansion, so T keeps one expansion per
//    softening its targets have: two slots, for h_max and h_min (a GC's stars inside a
//    subhalo's DM: every cell there holds both). A cell with a third softening (custom
//    set-ups only) accepts nothing; its leaves sum accepted cells target by target (M2P);
//  - deferred to T's children (T internal, S a leaf or not larger than T);
//  - split (S larger than T, or T a leaf);
//  - summed particle by particle with the exact pair softening (both leaves).
// b is the largest particle distance from the centre of mass (tree_moments), h the
// half-softening. A target's force depends only on the nodes above it, so an active
// subset, which runs only the nodes holding active particles, gets bitwise the forces
// of a full evaluation.

#ifndef TREE_KEY_BITS
#define TREE_KEY_BITS 21
#endif
#define FMM_STACK (8 * (TREE_KEY_BITS + 1))
// Targets summed at once in a leaf (a leaf at the deepest level may hold more).
#ifndef FMM_CHUNK
#define FMM_CHUNK 16
#endif

// Per node: cell = (com, G M), quad = (G S, <h>, <h^2>), size = (b, h_max, h_min, E), with
// E = 1 when the node's softenings take at most two values (it can hold expansions).
__kernel void fmm_cells(const uint n_nodes, const double G, __global const uint4* node, __global const double4* com_m,
                        __global const double8* second, __global const double* b_max,
                        __global const float* src_half_eps, __global double4* cell, __global double8* quad,
                        __global double4* size, __global uint* parent) {
  const uint k = get_global_id(0);
  if (k >= n_nodes) return;
  const uint4 nd = node[k];
  const double4 cm = com_m[k];
  const double8 s = second[k];
  cell[k] = (double4)(cm.xyz, G * cm.w);
  quad[k] = (double8)(G * s.s0, G * s.s1, G * s.s2, G * s.s3, G * s.s4, G * s.s5, s.s6, s.s7);
  float lo = INFINITY, hi = 0.0f;
  for (uint i = nd.x; i < nd.x + nd.y; ++i) {
    lo = fmin(lo, src_half_eps[i]);
    hi = fmax(hi, src_half_eps[i]);
  }
  bool two_valued = true;
  for (uint i = nd.x; i < nd.x + nd.y && two_valued; ++i) two_valued = src_half_eps[i] == lo || src_half_eps[i] == hi;
  size[k] = (double4)(b_max[k], hi, lo, two_valued ? 1.0 : 0.0);
  const uint nchild = nd.w >> 8;
  for (uint c = nd.z; c < nd.z + nchild; ++c) parent[c] = k;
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

inline bool fmm_accept(const double4 ct, const double4 st, const double4 cs, const double4 ss, const double inv_theta,
                       const double soft_open) {
  const double d = length(ct.xyz - cs.xyz);
  return d > (st.x + ss.x) * inv_theta && d - st.x > soft_open * (st.y + ss.y);
}

inline void fmm_source_terms(const double4 c, const double8 q, double* Q) {
  Q[0] = c.w;
  Q[1] = q.s0;
  Q[2] = q.s1;
  Q[3] = q.s2;
  Q[4] = q.s3;
  Q[5] = q.s4;
  Q[6] = q.s5;
}

// e^2 of a target with half-softening h against a cell: sum m (h + h_j)^2 / M.
inline double fmm_cell_e2(const double h, const double8 q) { return h * h + 2.0 * h * q.s6 + q.s7; }

// Source cell (c, q)'s monopole + quadrupole into the expansion L (up to `order`) about
// a point at X - c.xyz = X_rel from it, whose targets have half-softening h.
inline void fmm_m2l_cell(const double3 X_rel, const double h, const double4 c, const double8 q, const int order,
                         double* L) {
  double Q[7];
  fmm_source_terms(c, q, Q);
  fmm_m2l(X_rel, fmm_cell_e2(h, q), Q, order, L);
}

// Source cell (c, q) into target cell (ct, st)'s expansions: slot 0 for its targets of
// half-softening h_max, slot 1 (L + FMM_NL) for those of h_min. Returns the M2L count.
inline uint fmm_m2l_slots(const double4 ct, const double4 st, const double4 c, const double8 q, double* L) {
  fmm_m2l_cell(ct.xyz - c.xyz, st.y, c, q, FMM_ORDER, L);
  if (st.z == st.y) return 1;
  fmm_m2l_cell(ct.xyz - c.xyz, st.z, c, q, FMM_ORDER, L + FMM_NL);
  return 2;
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

// An internal target cell: pass 0 counts the sources it defers; pass 1 sums the
// accepted ones into L (both slots) and writes the deferred ones to out; pass 2 (no
// room) only sums.
inline uint fmm_internal_pass(const int pass, const uint t, const double4 ct, const double4 st,
                              __global const uint* pending, const uint n_pending, __global const uint4* node,
                              __global const double4* cell, __global const double8* quad,
                              __global const double4* size, const double inv_theta, const double soft_open,
                              double* L, __global uint* out, uint* m2l) {
  const bool expandable = st.w != 0.0;
  uint deferred = 0;
  fmm_source_walk walk = fmm_walk_begin();
  uint s;
  while (fmm_walk_next(&walk, pending, n_pending, &s)) {
    const double4 cs = cell[s], ss = size[s];
    const uint4 nd = node[s];
    if (expandable && fmm_accept(ct, st, cs, ss, inv_theta, soft_open)) {
      if (pass > 0) *m2l += fmm_m2l_slots(ct, st, cs, quad[s], L);
    } else if ((nd.w >> 8) == 0 || ss.x <= st.x) {
      if (pass == 1) out[deferred] = s;
      ++deferred;
    } else {
      fmm_walk_split(&walk, nd);
    }
  }
  return deferred;
}

__kernel void fmm_level(const uint level, const uint first, const uint count, __global const uint4* node,
                        __global const uint* parent, __global const double4* cell, __global const double8* quad,
                        __global const double4* size, __global const uint* node_active, __global double* expansion,
                        __global uint2* node_list, __global const uint* items_in, __global uint* items_out,
                        const uint items_cap, __global uint* items_used, const double inv_theta,
                        const double soft_open, const double G, __global const double4* src_double,
                        __global const float* src_half_eps, __global const uint* order,
                        __global const uint* active_flag, const int use_active, __global double4* acc_pot,
                        __global uint4* stats) {
  const uint j = get_global_id(0);
  if (j >= count) return;
  const uint t = first + j;
  if (!node_active[t]) return;
  const uint4 nd = node[t];
  const double4 ct = cell[t], st = size[t];
  // The parent's expansion and pending sources; the root's pending list is the root
  // itself (items_in[0] = 0 at level 0).
  // Each slot of T continues the parent's slot of the same softening (a parent with a
  // third softening holds zeros in both).
  double L[2 * FMM_NL];
  for (int k = 0; k < 2 * FMM_NL; ++k) L[k] = 0.0;
  __global const uint* pending = items_in;
  uint n_pending = 1;
  if (level > 0) {
    const uint up = parent[t];
    const double4 sp = size[up];
    const int slots = st.w == 0.0 ? 0 : st.y == st.z ? 1 : 2;
    for (int slot = 0; slot < slots && sp.w != 0.0; ++slot) {
      double Lp[FMM_NL];
      const size_t from = ((size_t)up * 2 + fmm_slot(sp, slot == 0 ? st.y : st.z)) * FMM_NL;
      for (int k = 0; k < FMM_NL; ++k) Lp[k] = expansion[from + k];
      fmm_l2l(Lp, ct.xyz - cell[up].xyz, L + slot * FMM_NL);
    }
    const uint2 pl = node_list[up];
    pending = items_in + pl.x;
    n_pending = pl.y;
  }
  uint m2l = 0, m2p = 0, p2p = 0, stored = 0;
  const uint nchild = nd.w >> 8;
  if (nchild > 0) {
    // Space for the deferred sources: counted first, then reserved (the host grows
    // items_out and reruns the level when it overflows).
    uint unused = 0;
    const uint n_def = fmm_internal_pass(0, t, ct, st, pending, n_pending, node, cell, quad, size, inv_theta,
                                         soft_open, L, items_out, &unused);
    const uint offset = atomic_add(items_used, n_def);
    const bool fits = offset + n_def <= items_cap;
    fmm_internal_pass(fits ? 1 : 2, t, ct, st, pending, n_pending, node, cell, quad, size, inv_theta, soft_open, L,
                      items_out + (fits ? offset : 0), &m2l);
    node_list[t] = (uint2)(offset, n_def);
    for (int k = 0; k < 2 * FMM_NL; ++k) expansion[(size_t)t * 2 * FMM_NL + k] = L[k];
    stats[t] = (uint4)(0, m2l, 0, 0);
    return;
  }

  // A leaf: its active targets in chunks; the first chunk's walk also builds L.
  const bool expandable = st.w != 0.0;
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
    double3 xt[FMM_CHUNK];
    double ht[FMM_CHUNK];
    for (uint l = 0; l < nt; ++l) {
      acc[l] = (double4)(0.0);
      xt[l] = src_double[tg[l]].xyz;
      ht[l] = src_half_eps[tg[l]];
    }
    fmm_source_walk walk = fmm_walk_begin();
    uint s;
    while (fmm_walk_next(&walk, pending, n_pending, &s)) {
      const double4 cs = cell[s], ss = size[s];
      const uint4 ns = node[s];
      if (fmm_accept(ct, st, cs, ss, inv_theta, soft_open)) {
        const double8 q = quad[s];
        if (expandable) {
          if (chunk == 0) m2l += fmm_m2l_slots(ct, st, cs, q, L);
        } else {
          // A third softening: each target with its own pair softening (Lt = Phi, grad Phi).
          for (uint l = 0; l < nt; ++l) {
            double Lt[4] = {0.0, 0.0, 0.0, 0.0};
            fmm_m2l_cell(xt[l] - cs.xyz, ht[l], cs, q, 1, Lt);
            acc[l] += (double4)(-Lt[1], -Lt[2], -Lt[3], Lt[0]);
          }
          m2p += nt;
        }
      } else if ((ns.w >> 8) > 0) {
        fmm_walk_split(&walk, ns);
      } else {
        for (uint i = ns.x; i < ns.x + ns.y; ++i) {
          const double4 sj = src_double[i];
          const double gm = G * sj.w, hj = src_half_eps[i];
          for (uint l = 0; l < nt; ++l) {
            const double3 d = sj.xyz - xt[l];
            const double e = ht[l] + hj;
            const double r2 = dot(d, d) + e * e;
            // The self-pair, and coincident point masses (as on the host), add nothing.
            if (tg[l] == i || r2 == 0.0) continue;
            const double w = rsqrt(r2);
            const double mw = gm * w;
            acc[l] += (double4)(mw * w * w * d, -mw);
          }
        }
        p2p += ns.y * nt;
      }
    }
    for (uint l = 0; l < nt; ++l)
      acc_pot[order[tg[l]]] = acc[l] + fmm_l2p(L + fmm_slot(st, ht[l]) * FMM_NL, xt[l] - ct.xyz);
    stored += nt;
  }
  stats[t] = (uint4)(p2p, m2l, m2p, stored);
}
