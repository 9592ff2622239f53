# Issue 33's L subset of Table 1, its LCu half: 6 LCu runs spread over r_p and v_t (three
# per r_p row, both signs), with paper-table1.yaml's names and seeds, settings pinned as in
# large-LCo.yaml except the fmm: LCu gains energy at theta 1.0 (+8.1e-6 of the total in
# its first 0.5 Gyr, ~1e-5 per Gyr), and at theta 0.7 with every active subset of more
# than 5% of the particles rebuilt, not refitted, +3.9e-7 at 0.5 Gyr
# (docs/validation.md#lcus-energy-at-todays-fmm-angles). A full evaluation takes ~1.8x
# theta 1.0's: ~2.5-3 h per run on 2 cores.
#   gcstream suite plan examples/suites/large-LCu.yaml --out large-LCu
#   gcstream suite run large-LCu --jobs 1
#   gcstream suite collect large-LCu --segment-deg 5,10,20
Suite:
  name: paper-table1
  seed: 2021
Base: ../SCo.yaml
Set:
  HostGalaxy:model: DB98
  Subhalo:particle_mass: 750
  Subhalo:softening: 0.02
  Subhalo:mass_fraction: 0.995
  Cluster:enabled: true
  Cluster:W0: 2.5
  Cluster:tidal_radius: 0.1
  Cluster:mass: 5e4
  Cluster:particle_mass: 5
  Cluster:softening: 0.002
  Orbit:radius: 60
  Orbit:eccentricity: 0
  Integration:t_end: 8
  Integration:dt_max: 1.0
  Integration:levels: 3
  Integration:long_levels: 0
  Integration:eta: 0.2
  Integration:host_orbit_criterion: true
  Integration:fixed_step: false
  Gravity:solver: fmm
  Gravity:fmm_theta: 0.7
  Gravity:fmm_target_theta: 0.7
  Gravity:fmm_refit_max_fraction: 0.05
  Output:snapshot_interval: 0.5
  Output:diagnostics_interval: 10
  Output:checkpoint_interval: 10   # minutes: a killed run loses less of its ~3 h (restarts are bitwise)
Grid:
  Subhalo:model: [LCu]
  Cluster:r_p: [0.5, 1.0]
  Cluster:v_t:
    per: [Subhalo:model, Cluster:r_p]
    values:
      "LCu, 0.5": [-51.8, 48.9, 50.9]
      "LCu, 1.0": [-43.0, -40.1, 44.0]
