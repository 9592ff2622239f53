# The cell-cell solver on a cusp (issue 18): examples/SCu.yaml, seed 1, with the tree's
# default (relative criterion, theta 1.0, alpha 0.02) and with the fmm at its defaults
# (theta 1.0, target theta 0.5), on identical initial conditions: the 8 Gyr states
# compared as gcstream was against gyrfalcON (bound fractions, stream statistics).
#   gcstream suite plan examples/suites/fmm-SCu.yaml --out suite-fmm-SCu
#   gcstream suite run suite-fmm-SCu && gcstream suite collect suite-fmm-SCu --segment-deg 5,10,20
Suite:
  name: fmm-SCu
  seed: 2021
Base: ../SCu.yaml
Grid:
  Gravity:solver: [tree, fmm]
  Gravity:fmm_theta: [1.0]
  Gravity:fmm_target_theta: [0.5]
  Seed:value: [1]
