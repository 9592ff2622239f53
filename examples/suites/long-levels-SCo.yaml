# Issue 33's physics criterion for Integration:long_levels on SCo (examples/SCo.yaml):
# today's steps (long_levels 0) against steps up to 2 Myr (long_levels 1), three seeds
# each: seed 1 on the same initial conditions, the others for the scatter between
# realisations at either setting (seeds 2 and 3 at long_levels 0 were added after the
# first four runs, 2026-12-24, which left SCo's sigma_Lz shift undecided). The
# criterion: each 8 Gyr quantity's difference in seed scatters, rms <= 1.2 and none
# beyond 2.5, |dE/E| <= 5e-6 (docs/validation.md#long-levels-steps-up-to-2-myr-on-sco-and-scu).
# Since 50d6ffa long_levels 1 runs take Integration:long_eta's default (0.1): the
# runs made before (binary bcc6771 and older) took the plain criterion (long_eta = eta).
# Cost: 478 s at long_levels 0, 338 s at 1 (seed 1, 2026-12-24, cores free on the 2-core AMD EPYC).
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
    values: {"0": [1, 2, 3], "1": [1, 2, 3]}
