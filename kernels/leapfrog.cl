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
// softening would put every particle on the finest level. An external field varies on
// a scale of its own instead, and with use_ext its limit ext_dt[k]
// (ExternalField::timestep_limits, e.g. external_timestep.cl) caps dt too.
// A step longer than the clock's (levels below long_levels) needs the criterion at
// long_factor = long_eta / eta to allow it too: the switches between such steps, which
// are not time-symmetric, then fall where the criterion has a margin (LCo lost energy
// steadily without it). long_factor >= 1 leaves the plain criterion.
// docs/time-steps.md lists every criterion.
__kernel void desired_levels(const uint n, __global const uint* index, const int use_index,
                             __global const double4* acc_pot, __global const float* softening,
                             __global const double* ext_dt, const int use_ext,
                             const double eta, const double dt_max, const uint max_level,
                             const uint long_levels, const double long_factor,
                             __global uchar* desired) {
  const uint k = get_global_id(0);
  if (k >= n) return;
  const uint i = gc_target(index, use_index, k);
  const double3 a = acc_pot[i].xyz;
  const double amag = length(a);
  double dt = amag > 0.0 ? eta * sqrt((double)softening[i] / amag) : dt_max;
  if (use_ext) dt = fmin(dt, ext_dt[k]);
  uint level = 0;
  while (level < max_level && dt_max / (double)(1u << level) > dt) ++level;
  const double dt_long = long_factor * dt;
  while (level < long_levels && dt_max / (double)(1u << level) > dt_long) ++level;
  desired[k] = (uchar)level;
}
