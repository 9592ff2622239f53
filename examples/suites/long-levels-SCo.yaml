# Issue 33's physics criterion for Integration:long_levels on SCo (examples/SCo.yaml):
# one run at today's steps (long_levels 0, seed 1) against the same initial conditions
# with steps up to 2 Myr (long_levels 1, seed 1), and two more seeds at long_levels 1
# for the scatter between realisations. The criterion: each 8 Gyr quantity's
# difference in seed scatters, rms <= 1.2 and none beyond 2.5, |dE/E| <= 5e-6.
# Cost: ~10 min per run on 2 cores at long_levels 0 (SCo 602 s, 2026-12-24).
#   gcstream suite plan examples/suites/long-levels-SCo.yaml --out suite-long-levels-SCo
#   gcstream suite run suite-long-levels-SCo --jobs 1
#   gcstream suite collect suite-long-levels-SCo --segment-deg 5,10
#   gcstream suite compare suite-long-levels-SCo --reference longlevels0_seed1 --scatter suite-long-levels-SCo
Suite:
  name: long-levels-SCo
  seed: 2021
Base: ../SCo.yaml
Grid:
  Integration:long_levels: [0, 1]
  Seed:value:
    per: [Integration:long_levels]
    values: {"0": [1], "1": [1, 2, 3]}
