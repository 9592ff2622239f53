# The cell-cell solver's defaults on SCo (issue 18): examples/SCo.yaml on the initial
# conditions of convergence-SCo.yaml (seed 1) with Gravity:solver fmm at opening angle
# 1.0 and the mass-weighted target theta 0.7 (bench tree, cusp body: median 1.0e-3, p99
# 6.4e-3; the plain target theta 0.5 it replaced: 1.2e-3 and 8.0e-3, 822 s on SCo).
#   gcstream suite plan examples/suites/fmm-defaults-SCo.yaml --out suite-fmm-defaults-SCo
#   gcstream suite run suite-fmm-defaults-SCo && gcstream suite collect suite-fmm-defaults-SCo --segment-deg 5,10,20
#   gcstream suite compare suite-fmm-defaults-SCo --reference openinggeometric_theta0.5_seed1 \
#       --reference-suite suite-convergence-SCo --scatter suite-SCo-seeds
Suite:
  name: fmm-defaults-SCo
  seed: 2021
Base: ../SCo.yaml
Grid:
  Gravity:solver: [fmm]
  Gravity:fmm_theta: [1.0]
  Gravity:fmm_target_theta: [0.7]
  Seed:value: [1]
