# The main job: the built-in run of `gcstream run` with no config (the README's first command).
# An in-situ globular cluster that fills its Jacobi radius at apocentre, King (1966) W0 = 2.5,
# 5e4 Msun in 5000 stars of 10 Msun, r_t = 0.2 kpc (r_J = 0.22 kpc at 60 kpc), on the orbit of
# insitu-eccentric.yaml (apocentre 60 kpc, pericentre 20 kpc, where r_J is ~0.1 kpc) in the DB98
# model-1 Milky Way; no subhalo. Every pericentre strips it: within 3 Gyr about half of its stars
# form a narrow, cold stream beside the bound remnant. (The paper's denser GC, r_t = 0.1 kpc,
# keeps 95% of its stars on this orbit for 8 Gyr: insitu-eccentric.yaml.) Fixed 1 Myr steps
# (1/40 of the dynamical time sqrt(r_h^3 / (G M / 2)) at the half-mass radius, 56 pc) and
# direct summation: 3000 steps of 2.5e7 pair interactions.
HostGalaxy:
  model: DB98
Subhalo:
  model: none
Cluster:
  enabled: true
  W0: 2.5
  tidal_radius: 0.2
  mass: 5e4
  particle_mass: 10
  softening: 0.002
Orbit:
  radius: 60
  eccentricity: 0.5
Integration:
  t_end: 3
  dt_max: 1
  fixed_step: true
Gravity:
  solver: direct
Output:
  directory: gcstream-demo
  snapshot_interval: 0.25
  diagnostics_interval: 10
Seed:
  value: 1
