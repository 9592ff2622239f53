// Leapfrog updates on double-precision state, for all particles or an index list.
// kick:  v += dt * (a_self + a_ext), where a_ext (e.g. the host galaxy's field) is an
//        optional second acceleration array; use_ext = 0 ignores it.
// drift: x += dt * v.

__kernel void kick(const uint n, __global const uint* index, const int use_index, __global double4* vel,
                   __global const double4* acc_pot, __global const double4* ext_acc, const int use_ext,
                   const double dt) {
  const uint k = get_global_id(0);
  if (k >= n) return;
  const uint i = gc_target(index, use_index, k);
  double4 a = acc_pot[i];
  a.w = 0.0;  // .w holds the potential, not an acceleration
  if (use_ext) a.xyz += ext_acc[i].xyz;
  vel[i] += dt * a;
}

__kernel void drift(const uint n, __global const uint* index, const int use_index, __global double4* pos,
                    __global const double4* vel, const double dt) {
  const uint k = get_global_id(0);
  if (k >= n) return;
  const uint i = gc_target(index, use_index, k);
  pos[i].xyz += dt * vel[i].xyz;
}
