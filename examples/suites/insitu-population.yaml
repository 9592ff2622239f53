# The in-situ population of the paper's Sec. 2 (its red points in Fig. 4): King W0 = 2.5
# GCs of r_t = 0.1 kpc and 3, 5 and 10e4 Msun (star particles of 5 Msun, 2 pc) launched
# at 60 kpc, the apocentre, on orbits of eccentricity 0 (circular), 0.3, 0.5 and 0.7
# (pericentres 60, 32, 20 and 10.6 kpc) in the DB98 Milky Way, each in a random direction
# (Seed:value, derived per run), 8 Gyr with direct summation and fixed 0.5 Myr steps,
# as examples/insitu-eccentric.yaml. 12 runs; the circular ones make no stream (r_t =
# 0.1 kpc underfills the ~0.2 kpc Jacobi radius at 60 kpc, so the GC loses almost no
# stars: docs/paper-comparison.md). Every setting that matters is pinned in Set:, so
# that a later change of a default or of the example neither alters nor restarts a run.
#   gcstream suite plan examples/suites/insitu-population.yaml --out insitu
#   gcstream suite run insitu --jobs 2 && gcstream suite collect insitu --segment-deg 5,10,20
Suite:
  name: insitu-population
  seed: 2021
Base: ../insitu-eccentric.yaml
Set:
  HostGalaxy:model: DB98
  Subhalo:model: none
  Cluster:enabled: true
  Cluster:W0: 2.5
  Cluster:tidal_radius: 0.1
  Cluster:particle_mass: 5
  Cluster:softening: 0.002
  Orbit:radius: 60
  Integration:t_end: 8
  Integration:dt_max: 0.5
  Integration:fixed_step: true
  Gravity:solver: direct
  Output:snapshot_interval: 0.5
  Output:diagnostics_interval: 10
Grid:
  Cluster:mass: [3e4, 5e4, 1e5]
  Orbit:eccentricity: [0, 0.3, 0.5, 0.7]
