// Tree build, step 2: particles in key order, and the octree nodes, one level at a time.
//
// A node is uint4 (first particle, particle count, first child, level | nchild << 8);
// children are contiguous and the nodes are stored level by level (breadth first).
// A node is split when it holds more than LEAF_SIZE particles and is above the
// deepest level; its non-empty octants become its children.

#ifndef TREE_KEY_BITS
#define TREE_KEY_BITS 21
#endif

// The rank (sorted position) of every original index, after a sort.
__kernel void tree_rank(const uint n, __global const uint* order, __global uint* rank) {
  const uint s = get_global_id(0);
  if (s >= n) return;
  rank[order[s]] = s;
}

// Sorted copies of the particle state: float32 positions relative to the reference
// point with G*m in .w (what the walk and the moments read) and half the softening
// (with_softening: a refit keeps the build's, as a particle's softening is fixed).
// Each item reads its particle in index order and writes it at its rank: the reads
// stream and the scattered writes do not wait on memory, where reading in sorted
// order (random reads) stalled on every particle. Every array written costs a cache
// line per particle: a double copy for the moments took a third of the gather.
__kernel void tree_gather(const uint n, __global const uint* rank, __global const double4* pos,
                          __global const double* mass, __global const float* softening, const double4 reference,
                          const double G, const int with_softening, __global float4* src,
                          __global float* src_half_eps) {
  const uint i = get_global_id(0);
  if (i >= n) return;
  const uint s = rank[i];
  const double4 p = pos[i];
  src[s] = (float4)((float)(p.x - reference.x), (float)(p.y - reference.y), (float)(p.z - reference.z),
                    (float)(G * mass[i]));
  if (with_softening) src_half_eps[s] = 0.5f * softening[i];
}

inline uint tree_digit(ulong key, uint level) {  // octant at `level` (1 = below the root)
  return (uint)(key >> (3 * (TREE_KEY_BITS - level))) & 7u;
}

// First index in [b, e) whose digit at `level` is >= o (digits are sorted there).
inline uint tree_lower_bound(__global const ulong* keys, uint b, uint e, uint level, uint o) {
  while (b < e) {
    const uint mid = b + (e - b) / 2;
    if (tree_digit(keys[mid], level) < o) b = mid + 1;
    else e = mid;
  }
  return b;
}

// For the `count` nodes of one level starting at node `first`: the number of children
// of each (0 for a leaf) and their particle ranges (uint2 start, count; empty slots 0).
__kernel void tree_split(const uint level, const uint first, const uint count, const uint leaf_size,
                         __global const uint4* node, __global const ulong* keys, __global uint* n_children,
                         __global uint2* child_range) {
  const uint j = get_global_id(0);
  if (j >= count) return;
  const uint4 nd = node[first + j];
  uint k = 0;
  if (nd.y > leaf_size && level < TREE_KEY_BITS) {
    const uint end = nd.x + nd.y;
    uint b = nd.x;
    for (uint o = 0; o < 8; ++o) {
      const uint e = o == 7 ? end : tree_lower_bound(keys, b, end, level + 1, o + 1);
      if (e > b) child_range[8 * j + k++] = (uint2)(b, e - b);
      b = e;
    }
  }
  for (uint slot = k; slot < 8; ++slot) child_range[8 * j + slot] = (uint2)(0, 0);
  n_children[j] = k;
}

// After the scan of n_children: creates the children of the level's split nodes at
// next_first + offset[j] and links their parents to them.
__kernel void tree_link(const uint level, const uint first, const uint count, const uint next_first,
                        __global uint4* node, __global const uint* offset, __global const uint2* child_range) {
  const uint j = get_global_id(0);
  if (j >= count) return;
  const uint base = next_first + offset[j];
  uint k = 0;
  for (; k < 8; ++k) {
    const uint2 r = child_range[8 * j + k];
    if (r.y == 0) break;
    node[base + k] = (uint4)(r.x, r.y, 0, level + 1);
  }
  if (k > 0) {
    node[first + j].z = base;
    node[first + j].w = level | (k << 8);
  }
}
