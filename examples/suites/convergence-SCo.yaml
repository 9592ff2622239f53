# Convergence in the tree's opening angle (issue 18): examples/SCo.yaml on identical
# initial conditions (seed 1) at theta 0.5 (the tight reference), 0.7, 0.9 (the
# default; the same run as SCo-seeds.yaml's seed1) and 1.0. The differences between
# them at 8 Gyr (f_GC, the subhalo's bound mass, r_COM, the stream statistics) are read
# against the scatter between seeds that SCo-seeds.yaml measures. ~40 min per run at
# theta 0.9 on the 2 idle CPU cores here, ~2.9x that at 0.5 (bench tree: 0.65 s against
# 0.22 s per evaluation of the 1.43e5 body).
#   gcstream suite plan examples/suites/convergence-SCo.yaml --out suite-convergence-SCo
#   gcstream suite run suite-convergence-SCo --jobs 1 && gcstream suite collect suite-convergence-SCo
Suite:
  name: convergence-SCo
  seed: 2021
Base: ../SCo.yaml
# The tree, as these runs were made (auto took it until the fmm became its choice
# above Gravity:direct_max_particles); Set keeps it out of the run names.
Set:
  Gravity:solver: tree
Grid:
  # As measured (README): the geometric criterion, the default until issue 18's study.
  Gravity:opening: [geometric]
  # The reference and the loosest first: a suite stopped early already brackets the default.
  Gravity:theta: [0.5, 1.0, 0.9, 0.7]
  Seed:value: [1]
