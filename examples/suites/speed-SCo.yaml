# The cheapest candidate defaults (issue 18), on the initial conditions of
# convergence-SCo.yaml (examples/SCo.yaml, seed 1): the geometric opening angle 1.0
# (within the seed scatter of theta 0.5 in convergence-SCo) with longer DM steps,
# dt_max 2 Myr (levels 4) and 4 Myr (levels 5), both with the same finest step of
# 0.125 Myr. The self-gravity criterion dt = eta sqrt(eps / |a|) asks for >= 2.6 Myr
# in SCo's subhalo, so dt_max 1 caps the DM's steps; the GC's stars take 0.5 Myr either
# way, and after the subhalo dissolves its debris needs still longer steps.
#   gcstream suite plan examples/suites/speed-SCo.yaml --out suite-speed-SCo
#   gcstream suite run suite-speed-SCo && gcstream suite collect suite-speed-SCo --segment-deg 5,10,20
#   gcstream suite compare suite-speed-SCo --reference openinggeometric_theta0.5_seed1 \
#       --reference-suite suite-convergence-SCo --scatter suite-SCo-seeds
Suite:
  name: speed-SCo
  seed: 2021
Base: ../SCo.yaml
# The tree, as these runs were made (auto took it until the fmm became its choice
# above Gravity:direct_max_particles); Set keeps it out of the run names.
Set:
  Gravity:solver: tree
Grid:
  # As measured (README): the geometric criterion, the default until issue 18's study.
  Gravity:opening: [geometric]
  Gravity:theta: [1.0]
  Integration:dt_max: [2.0, 4.0]
  Integration:levels:
    per: [Integration:dt_max]
    values: {"2.0": [4], "4.0": [5]}
  # Diagnostics on whole steps: every 10 Myr, or 8 with 4 Myr steps.
  Output:diagnostics_interval:
    per: [Integration:dt_max]
    values: {"2.0": [10], "4.0": [8]}
  Seed:value: [1]
