# The cell-cell solver on SCo (issue 18): examples/SCo.yaml on the initial conditions
# of convergence-SCo.yaml (seed 1) with Gravity:solver fmm at its opening angle 0.9
# (bench tree: median 9.4e-4, p99 8.9e-3 on the cusp body, at half the tree's time).
#   gcstream suite plan examples/suites/fmm-SCo.yaml --out suite-fmm-SCo
#   gcstream suite run suite-fmm-SCo && gcstream suite collect suite-fmm-SCo --segment-deg 5,10,20
#   gcstream suite compare suite-fmm-SCo --reference openinggeometric_theta0.5_seed1 \
#       --reference-suite suite-convergence-SCo --scatter suite-SCo-seeds
Suite:
  name: fmm-SCo
  seed: 2021
Base: ../SCo.yaml
Grid:
  Gravity:solver: [fmm]
  Gravity:fmm_theta: [0.9]
  Gravity:fmm_target_theta: [1.0]  # (this check predates the target-side limit)
  Seed:value: [1]
