# The paper's 45 small-subhalo runs of Table 1 (SCu: 21, SCo: 24), frozen for the
# comparison campaign (docs/paper-comparison.md): the runs of paper-table1.yaml with the
# same names and seeds (same suite seed, same grid), every setting that matters pinned in
# Set: at the defaults validated on 2026-12-24 (the fmm at theta 1.0 and target theta 0.7,
# block steps from 1 Myr on 3 levels), so that a later change of a default (the
# large-subhalo issue may change the steps) neither alters nor restarts a campaign run.
# About 10 min per run on 2 cores (SCo 595 s, SCu ~455-600 s), ~7-8 h for the 45.
#   gcstream suite plan examples/suites/small-subhalos.yaml --out small
#   gcstream suite run small --jobs 2 && gcstream suite collect small --segment-deg 5,10,20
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
  Integration:eta: 0.2
  Integration:host_orbit_criterion: true
  Integration:fixed_step: false
  # Integration:long_levels (0: steps of at most dt_max) came after the campaign's
  # binary, which refuses the key; a later binary's default 0 is the same steps.
  Gravity:solver: fmm
  Gravity:fmm_theta: 1.0
  Gravity:fmm_target_theta: 0.7
  Output:snapshot_interval: 0.5
  Output:diagnostics_interval: 10
Grid:
  Subhalo:model: [SCu, SCo]
  Cluster:r_p: [0.5, 1.0]
  Cluster:v_t: table1
