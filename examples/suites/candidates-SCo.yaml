# Candidate defaults for speed (issue 18), on the initial conditions of
# convergence-SCo.yaml (examples/SCo.yaml, seed 1):
# - the relative opening criterion at theta 1.0, alpha 0.02 (bench tree: ~10% fewer
#   interactions than geometric theta 0.9, at smaller errors);
# - DM steps of 2 Myr (dt_max 2, levels 4: the same finest step of 0.125 Myr; ~10%
#   less force time in the first 50 Myr).
# Each is read against the theta 0.5 reference and the scatter between seeds:
#   gcstream suite plan examples/suites/candidates-SCo.yaml --out suite-candidates-SCo
#   gcstream suite run suite-candidates-SCo --jobs 1 && gcstream suite collect suite-candidates-SCo --segment-deg 5,10,20
#   gcstream suite compare suite-candidates-SCo --reference openinggeometric_theta0.5_seed1 \
#       --reference-suite suite-convergence-SCo --scatter suite-SCo-seeds
Suite:
  name: candidates-SCo
  seed: 2021
Base: ../SCo.yaml
# The tree, as these runs were made (auto took it until the fmm became its choice
# above Gravity:direct_max_particles); Set keeps it out of the run names.
Set:
  Gravity:solver: tree
Grid:
  Gravity:opening: [relative, geometric]
  Gravity:theta:
    per: [Gravity:opening]
    values: {"relative": [1.0], "geometric": [0.9]}
  Gravity:alpha: [0.02]
  Integration:dt_max:
    per: [Gravity:opening]
    values: {"relative": [1.0], "geometric": [2.0]}
  Integration:levels:
    per: [Gravity:opening]
    values: {"relative": [3], "geometric": [4]}
  Seed:value: [1]
