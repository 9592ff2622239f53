# Isolated core (paper Appendix A, the resolution test): the King W0 = 2.5 GC
# (5e4 Msun, 1e4 stars of 5 Msun, 2 pc) in an isolated cored Dehnen subhalo,
# M0 = 1e8 Msun, r0 = 0.75 kpc, gamma = 0 (750 Msun DM particles, 20 pc), with no host
# galaxy (Orbit is then unused). The GC starts at r_p = 0.5 kpc with v_t = 11 km/s, an
# eccentric orbit inside the subhalo. Expected: the GC survives, losing few stars.
# 6 Gyr (the paper's figure), block steps from 1 Myr down to 0.125 Myr.
HostGalaxy:
  model: none
Subhalo:
  model: custom
  mass: 1e8
  r0: 0.75
  gamma: 0
  particle_mass: 750
  softening: 0.02
  mass_fraction: 0.995
Cluster:
  enabled: true
  W0: 2.5
  tidal_radius: 0.1
  mass: 5e4
  particle_mass: 5
  softening: 0.002
  r_p: 0.5
  v_t: 11
Integration:
  t_end: 6
  dt_max: 1.0
  levels: 3
  fixed_step: false
Gravity:
  solver: auto        # the fmm above direct_max_particles: fmm_theta 1.0, fmm_target_theta 0.7
  theta: 1.0          # the tree's (solver: tree), with the relative opening criterion
  opening: relative   # (alpha 0.02): README, issue 18's study
  alpha: 0.02
Output:
  directory: run-isolated-core
  snapshot_interval: 0.5
  diagnostics_interval: 10
Seed:
  value: 1
