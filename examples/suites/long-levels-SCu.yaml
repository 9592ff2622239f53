# Issue 33's physics criterion for Integration:long_levels on SCu (examples/SCu.yaml):
# today's steps (long_levels 0) against steps up to 2 Myr (long_levels 1), three seeds
# each: seed 1 on the same initial conditions, the others for the scatter between
# realisations at either setting (seeds 2 and 3 at long_levels 0 were added after the
# first four runs, 2026-12-24, which left SCo's sigma_Lz shift undecided). The
# criterion: each 8 Gyr quantity's difference in seed scatters, rms <= 1.2 and none
# beyond 2.5, |dE/E| <= 5e-6 (docs/validation.md#long-levels-steps-up-to-2-myr-on-sco-and-scu).
# Since 50d6ffa long_levels 1 runs take Integration:long_eta's default (0.1): the
# runs made before (binary bcc6771 and older) took the plain criterion (long_eta = eta).
# Cost: 588 s at long_levels 0, 470 s at 1 (seed 1, 2026-12-24, cores free on the 2-core AMD EPYC).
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
    values: {"0": [1, 2, 3], "1": [1, 2, 3]}
