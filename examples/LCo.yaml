# LCo: an accreted GC (paper Sec. 3, Table 1).
# The paper's large cored subhalo, Dehnen M0 = 1e9 Msun, r0 = 1.6 kpc, gamma = 0
# (1.33e6 DM particles of 750 Msun, softening 20 pc, sampled to 99.5% of the mass),
# on a 60 kpc circular orbit in the DB98 model-1 Milky Way, with the King W0 = 2.5 GC
# (5e4 Msun, 1e4 stars of 5 Msun, 2 pc) launched at r_p = 0.5 kpc, v_t = 19.6 km/s
# (prograde; one of Table 1's pairs). 8 Gyr with block steps from 1 Myr down to
# 0.125 Myr; the fmm solver (auto) at this size. Subhalo mass, r0 and gamma come from
# the preset; set them here to change them.
HostGalaxy:
  model: DB98
Subhalo:
  model: LCo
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
  v_t: 19.6
Orbit:
  radius: 60
  eccentricity: 0
Integration:
  t_end: 8
  dt_max: 1.0
  levels: 3
  fixed_step: false
Gravity:
  solver: auto        # the fmm above direct_max_particles: fmm_theta 1.0, fmm_target_theta 0.7
  theta: 1.0          # the tree's (solver: tree), with the relative opening criterion
  opening: relative   # (alpha 0.02): README, issue 18's study
  alpha: 0.02
Output:
  directory: run-LCo
  snapshot_interval: 0.5
  diagnostics_interval: 10
Seed:
  value: 1
