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

// Block-step kick: v += factor * (dt_max / 2^level[i]) * (a_self + a_ext) for the
// listed particles (factor 0.5 for the half kicks of KDK).
__kernel void kick_levels(const uint n, __global const uint* index, const int use_index, __global double4* vel,
                          __global const double4* acc_pot, __global const double4* ext_acc, const int use_ext,
                          __global const uchar* level, const double dt_max, const double factor) {
  const uint k = get_global_id(0);
  if (k >= n) return;
  const uint i = gc_target(index, use_index, k);
  double4 a = acc_pot[i];
  a.w = 0.0;
  if (use_ext) a.xyz += ext_acc[i].xyz;
  vel[i] += (factor * dt_max / (double)(1u << level[i])) * a;
}

// The level each listed particle wants: the smallest k with dt_max / 2^k <= dt, where
// dt = eta sqrt(eps / |a|) (GADGET's criterion; a jerk term |a| / |da/dt| from the
// last step's backward difference was tried and removed: its level choice is not
// time-symmetric and block steps then lost energy linearly). Clamped to [0, max_level].
// |a| is the self-gravity only: the host's ~600 (km/s)^2/kpc pull at 60 kpc over a 2 pc
// softening would put every particle on the finest level.
// The host field varies on the scale of the galactocentric radius r instead, so with
// use_ext its terms are dt <= eta sqrt(r / |a_host|) and dt <= eta r / |v| (the time to
// fall to the centre, which shrinks ahead of a plunge): ~60 Myr at 60 kpc (beyond
// dt_max), well under 1 Myr for debris plunging through the bulge, which coarse steps
// would kick out of energy balance.
__kernel void desired_levels(const uint n, __global const uint* index, const int use_index,
                             __global const double4* acc_pot, __global const float* softening,
                             __global const double4* pos, __global const double4* vel,
                             __global const double4* ext_acc, const int use_ext,
                             const double eta, const double dt_max, const uint max_level,
                             __global uchar* desired) {
  const uint k = get_global_id(0);
  if (k >= n) return;
  const uint i = gc_target(index, use_index, k);
  const double3 a = acc_pot[i].xyz;
  const double amag = length(a);
  double dt = amag > 0.0 ? eta * sqrt((double)softening[i] / amag) : dt_max;
  if (use_ext) {
    const double r = length(pos[i].xyz), a_host = length(ext_acc[i].xyz), v = length(vel[i].xyz);
    if (a_host > 0.0) dt = fmin(dt, eta * sqrt(r / a_host));
    if (v > 0.0) dt = fmin(dt, eta * r / v);
  }
  uint level = 0;
  while (level < max_level && dt_max / (double)(1u << level) > dt) ++level;
  desired[k] = (uchar)level;
}
