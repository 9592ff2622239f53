// The relative opening criterion's previous accelerations (tree_walk.cl): after an
// evaluation, each active particle's |a| from self-gravity, at its own index, as the
// next walk reads it. all: the active set is every particle (no index list).
__kernel void tree_store_open_acc(const uint n_active, __global const uint* index, const int all,
                                  __global const double4* acc_pot, __global float* open_acc) {
  const uint k = get_global_id(0);
  if (k >= n_active) return;
  const uint i = all ? k : index[k];
  open_acc[i] = (float)length(acc_pot[i].xyz);
}
