# Issue 33's physics criterion for Integration:long_levels on SCu (examples/SCu.yaml):
# one run at today's steps (long_levels 0, seed 1) against the same initial conditions
# with steps up to 2 Myr (long_levels 1, seed 1), and two more seeds at long_levels 1
# for the scatter between realisations. The criterion: each 8 Gyr quantity's
# difference in seed scatters, rms <= 1.2 and none beyond 2.5, |dE/E| <= 5e-6.
# Cost: ~10 min per run on 2 cores at long_levels 0 (SCo 602 s, 2026-12-24).
#   gcstream suite plan examples/suites/long-levels-SCu.yaml --out suite-long-levels-SCu
#   gcstream suite run suite-long-levels-SCu --jobs 1
#   gcstream suite collect suite-long-levels-SCu --segment-deg 5,10
#   gcstream suite compare suite-long-levels-SCu --reference longlevels0_seed1 --scatter suite-long-levels-SCu
Suite:
  name: long-levels-SCu
  seed: 2021
Base: ../SCu.yaml
Grid:
  Integration:long_levels: [0, 1]
  Seed:value:
    per: [Integration:long_levels]
    values: {"0": [1], "1": [1, 2, 3]}
