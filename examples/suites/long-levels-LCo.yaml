# Issue 33's physics criterion for Integration:long_levels on LCo (examples/LCo.yaml):
# one run at today's steps (long_levels 0, seed 1) against the same initial conditions
# with steps up to 2 Myr (long_levels 1, seed 1), and two more seeds at long_levels 1
# for the scatter between realisations. The criterion: each 8 Gyr quantity's
# difference in seed scatters, rms <= 1.2 and none beyond 2.5, |dE/E| <= 5e-6.
# Since 50d6ffa long_levels 1 runs take Integration:long_eta's default (0.1): the
# runs made before (binary bcc6771 and older) took the plain criterion (long_eta = eta).
# Cost: ~1.6-1.7 h per run at long_levels 0 (extrapolated from 100 Myr, 2026-12-24).
#   gcstream suite plan examples/suites/long-levels-LCo.yaml --out suite-long-levels-LCo
#   gcstream suite run suite-long-levels-LCo --jobs 1
#   gcstream suite collect suite-long-levels-LCo --segment-deg 5,10
#   gcstream suite compare suite-long-levels-LCo --reference longlevels0_seed1 --scatter suite-long-levels-LCo
Suite:
  name: long-levels-LCo
  seed: 2021
Base: ../LCo.yaml
Grid:
  Integration:long_levels: [0, 1]
  Seed:value:
    per: [Integration:long_levels]
    values: {"0": [1], "1": [1, 2, 3]}
