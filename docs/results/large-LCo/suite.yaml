# The resolved suite of `gcstream suite plan` (/work/main/examples/suites/large-LCo.yaml): the base config with every value
# written out; `gcstream suite plan` of this file gives the identical plan.
Suite:
  name: paper-table1
  seed: 2021
Base:
  HostGalaxy:
    model: DB98
    galpot_file: ""
  Subhalo:
    model: SCo
    particle_mass: 750
    softening: 0.02
    mass_fraction: 0.995
    softened_df: true
  Cluster:
    enabled: true
    W0: 2.5
    tidal_radius: 0.1
    mass: 50000
    particle_mass: 5
    softening: 0.002
    r_p: 1
    v_t: 4.9
    launch_direction: random
    softened_df: true
  StellarHalo:
    enabled: false
    mass: 1e5
    r0: 0.5
    gamma: 0
    particle_mass: 5
    softening: 0.002
  Orbit:
    radius: 60
    eccentricity: 0
    direction_seed: 0
  Integration:
    t_end: 8
    dt_max: 1
    levels: 3
    long_levels: 0
    eta: 0.2
    long_eta: 0.1
    host_orbit_criterion: true
    fixed_step: false
  Gravity:
    solver: fmm
    fmm_theta: 1
    fmm_target_theta: 0.7
    theta: 1
    opening: relative
    alpha: 0.02
    direct_max_particles: 20000
  Output:
    directory: run-SCo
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
  Subhalo:model: [LCo]
  Cluster:r_p: [0.5, 1.0]
  Cluster:v_t:
    per: [Subhalo:model, Cluster:r_p]
    values:
      LCo, 0.5: [-24.5, -17.6, 20.5]
      LCo, 1.0: [-13.7, 16.6, 22.5]
