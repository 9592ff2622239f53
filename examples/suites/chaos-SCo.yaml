# How far two runs of the same initial conditions drift apart when their forces barely
# differ (issue 18): examples/SCo.yaml, seed 1, at theta 0.9001 against
# convergence-SCo.yaml's theta 0.9. Opening radii 1e-4 apart open a few cells near the
# boundary differently; runs are bitwise reproducible, so any difference is the system's
# chaos amplifying those tiny force differences. If their 8 Gyr statistics differ
# by ~sqrt(2) seed scatters, as two realisations do, the differences between opening
# angles carry no information beyond that, and one seed per setting cannot resolve a bias.
#   gcstream suite plan examples/suites/chaos-SCo.yaml --out suite-chaos-SCo
#   gcstream suite run suite-chaos-SCo && gcstream suite collect suite-chaos-SCo --segment-deg 5,10,20
#   gcstream suite compare suite-chaos-SCo --reference openinggeometric_theta0.9_seed1 \
#       --reference-suite suite-convergence-SCo --scatter suite-SCo-seeds
Suite:
  name: chaos-SCo
  seed: 2021
Base: ../SCo.yaml
# The tree, as these runs were made (auto took it until the fmm became its choice
# above Gravity:direct_max_particles); Set keeps it out of the run names.
Set:
  Gravity:solver: tree
Grid:
  # As measured (README): the geometric criterion, the default until issue 18's study.
  Gravity:opening: [geometric]
  Gravity:theta: [0.9001]
  Seed:value: [1]
