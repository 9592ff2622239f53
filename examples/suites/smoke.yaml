# The smoke suite: eight small runs for tests and first contact (a few seconds each on
# 2 cores (2026-12-24)). A King GC that overfills its Jacobi radius (W0 = 2.5, 5e4 Msun in 2000 stars,
# r_t = 0.2 kpc) launched in a coarse SCu or SCo subhalo (DM particles of 1e6 Msun) on
# an eccentric orbit in the DB98 Milky Way; the launch speeds are Table 1's largest, so the
# GC leaves its subhalo and sheds a stream within the simulated 3 Gyr. Runs last long enough
# (t_end 3) to be past their set-up at slurmctld's first time-limit check in the tests, on
# PoCL and on Intel's faster runtime alike (at t_end 1.5 Intel's runs ended before it).
Suite:
  name: smoke
  seed: 7
Base:
  HostGalaxy:
    model: DB98
  Subhalo:
    model: SCu
    particle_mass: 1e6
    softening: 0.05
  Cluster:
    W0: 2.5
    tidal_radius: 0.2
    mass: 5e4
    particle_mass: 25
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
    snapshot_interval: 0.25
    diagnostics_interval: 10
Grid:
  Subhalo:model: [SCu, SCo]
  Cluster:r_p: [0.5]
  Cluster:v_t:
    per: [Subhalo:model, Cluster:r_p]
    values:
      "SCu,0.5": [-20.5, -19.6, 19.6, 20.5]
      "SCo,0.5": [-11.7, -10.8, 10.8, 11.7]
