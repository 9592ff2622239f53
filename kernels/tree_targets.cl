// The groups an active index list touches. Groups are fixed chunks of GROUP particles
// in key order, the same a full evaluation walks, so an active particle gets exactly
// (bitwise) the force it gets in a full evaluation, whoever else is active.

// flag[s] = 1 for active sorted positions s, group_flag[s / group] = 1 for their groups.
__kernel void tree_mark_targets(const uint n_active, __global const uint* index, __global const uint* rank,
                                const uint group, __global uint* flag, __global uint* group_flag) {
  const uint k = get_global_id(0);
  if (k >= n_active) return;
  const uint s = rank[index[k]];
  flag[s] = 1;
  group_flag[s / group] = 1;
}

// After the exclusive scan of the group flags (offset, sum `total`): the list of
// flagged groups in key order.
__kernel void tree_compact_groups(const uint n_groups, __global const uint* offset, __global const uint* total,
                                  __global uint* group_list) {
  const uint g = get_global_id(0);
  if (g >= n_groups) return;
  const uint next = g + 1 < n_groups ? offset[g + 1] : *total;
  if (next > offset[g]) group_list[offset[g]] = g;
}
