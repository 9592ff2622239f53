# Quick demo: the built-in run of `gcstream run` with no config (the README's main job).
# An in-situ globular cluster, King (1966) W0 = 2.5, r_t = 0.1 kpc, 5e4 Msun in 1e4 stars of
# 5 Msun (the paper's resolution), alone on a 60 kpc circular orbit in the DB98 model-1
# Milky Way; no subhalo. To stay near a minute or two on 2 CPU cores it runs 1.5 Gyr (under
# one 1.8 Gyr orbit) with a fixed 0.5 Myr step (the GC's crossing time is ~70 Myr) and
# direct summation: 3000 steps of 1e8 pair interactions, ~80 steps/s with PoCL there.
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
  t_end: 1.5
  dt_max: 0.5
  fixed_step: true
Gravity:
  solver: direct
Output:
  directory: gcstream-demo
  snapshot_interval: 0.25
  diagnostics_interval: 10
Seed:
  value: 1
