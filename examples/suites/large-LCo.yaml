# Issue 33's L subset of Table 1, its LCo half: 6 LCo runs spread over r_p and v_t (three
# per r_p row, both signs), with paper-table1.yaml's names and seeds (same suite seed, same
# names), every setting that matters pinned in Set: as in small-subhalos.yaml (the fmm at
# theta 1.0 and target theta 0.7, block steps from 1 Myr on 3 levels, long_levels 0: steps
# up to 2 Myr have not passed the physics criterion on LCo, whose 8 Gyr at long_levels 1
# drifted by -8.6e-6, docs/validation.md), so that the L rows join the small-subhalo
# campaign's populations. ~1.5-2 h per run on 2 cores (LCo's 8 Gyr: 3058 s at long_levels
# 1; long_levels 0 ~1.6x its step work), ~10 h in all. Its LCu half, which needs a tighter
# fmm angle, is large-LCu.yaml.
#   gcstream suite plan examples/suites/large-LCo.yaml --out large
#   gcstream suite run large --jobs 1 --runs LCo_rp0.5_vt20.5,LCo_rp1.0_vt-13.7,LCo_rp0.5_vt-17.6,LCo_rp1.0_vt22.5,LCo_rp0.5_vt-24.5,LCo_rp1.0_vt16.6
#   gcstream suite collect large --segment-deg 5,10,20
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
  Gravity:fmm_theta: 1.0
  Gravity:fmm_target_theta: 0.7
  Output:snapshot_interval: 0.5
  Output:diagnostics_interval: 10
Grid:
  Subhalo:model: [LCo]
  Cluster:r_p: [0.5, 1.0]
  Cluster:v_t:
    per: [Subhalo:model, Cluster:r_p]
    values:
      "LCo, 0.5": [-24.5, -17.6, 20.5]
      "LCo, 1.0": [-13.7, 16.6, 22.5]
