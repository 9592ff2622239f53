# The resolved suite of `gcstream suite plan` (/work/main/examples/suites/insitu-population.yaml): the base config with every value
# written out; `gcstream suite plan` of this file gives the identical plan.
Suite:
  name: insitu-population
  seed: 2021
Base:
  HostGalaxy:
    model: DB98
    galpot_file: ""
  Subhalo:
    model: none
    mass: 1e8
    r0: 0.75
    gamma: 1
    particle_mass: 750
    softening: 0.02
    mass_fraction: 0.995
  Cluster:
    enabled: true
    W0: 2.5
    tidal_radius: 0.1
    mass: 50000
    particle_mass: 5
    softening: 0.002
    r_p: 0.5
    v_t: 0
  StellarHalo:
    enabled: false
    mass: 1e5
    r0: 0.5
    gamma: 0
    particle_mass: 5
    softening: 0.002
  Orbit:
    radius: 60
    eccentricity: 0.5
    direction_seed: 0
  Integration:
    t_end: 8
    dt_max: 0.5
    levels: 6
    eta: 0.2
    host_orbit_criterion: true
    fixed_step: true
  Gravity:
    solver: direct
    fmm_theta: 1
    fmm_target_theta: 0.7
    theta: 1
    opening: relative
    alpha: 0.02
    direct_max_particles: 20000
  Output:
    directory: run-insitu-eccentric
    snapshot_interval: 0.5
    diagnostics_interval: 10
    checkpoint_interval: 30
    max_run_time: 0
    overwrite: false
  InitialConditions:
    file: ""
  Seed:
    value: 1
Grid:
  Cluster:mass: [3e4, 5e4, 1e5]
  Orbit:eccentricity: [0, 0.3, 0.5, 0.7]
