# In-situ GC, circular orbit (paper Sec. 2): a King (1966) W0 = 2.5 globular cluster,
# r_t = 0.1 kpc, 5e4 Msun in 1e4 stars of 5 Msun, softening 2 pc, alone on a 60 kpc
# circular orbit in the DB98 model-1 Milky Way; no subhalo. Snapshots every 0.5 Gyr.
# 8 Gyr with a fixed 0.5 Myr step (1/34 of the King core's dynamical time; gyrfalcON's
# reference run used 0.24 Myr: -P Integration:dt_max=0.25 halves the step and doubles
# the time), direct summation. 4-5 minutes on 2 free CPU cores with PoCL (221-226 s on
# 2026-12-13; 490-700 s with two such runs sharing the cores on 2026-12-24, a 2-core
# AMD EPYC with AVX-512).
HostGalaxy:
  model: DB98
Subhalo:
  model: none
Cluster:
  enabled: true
  W0: 2.5
  tidal_radius: 0.1
  mass: 5e4
  particle_mass: 5
  softening: 0.002
Orbit:
  radius: 60
  eccentricity: 0
Integration:
  t_end: 8
  dt_max: 0.5
  fixed_step: true
Gravity:
  solver: direct
Output:
  directory: run-insitu-circular
  snapshot_interval: 0.5
  diagnostics_interval: 10
Seed:
  value: 1
