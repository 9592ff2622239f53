// The step limit of an external field that varies on the scale of the distance from its
// centre c (the host galaxy: c = 0), after SWIFT's external_gravity_timestep. For the
// k-th listed particle, at distance r = |x - c| with the field's pull a_ext there:
//   dt <= eta sqrt(r / |a_ext|)   (the field's own dynamical time at r), and
//   dt <= eta r / |v|             (the time to fall to the centre, which shrinks ahead of
//                                  a plunge through the bulge).
// ~60 Myr at 60 kpc in DB98 (beyond any dt_max), well under 1 Myr for debris plunging
// through the centre, which coarse steps would kick out of energy balance.
// dt_limit[k] = +inf where neither applies (no pull, at rest). docs/time-steps.md.
__kernel void centred_field_timestep(const uint n, __global const uint* index, const int use_index,
                                     __global const double4* pos, __global const double4* vel,
                                     __global const double4* ext_acc, const double4 centre, const double eta,
                                     __global double* dt_limit) {
  const uint k = get_global_id(0);
  if (k >= n) return;
  const uint i = gc_target(index, use_index, k);
  const double r = length(pos[i].xyz - centre.xyz), a_ext = length(ext_acc[i].xyz), v = length(vel[i].xyz);
  double dt = INFINITY;
  if (a_ext > 0.0) dt = eta * sqrt(r / a_ext);
  if (v > 0.0) dt = fmin(dt, eta * r / v);
  dt_limit[k] = dt;
}
