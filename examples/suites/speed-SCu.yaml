# Longer DM steps on the cusp (issue 18): examples/SCu.yaml (seed 1) at dt_max 1 Myr
# (levels 3, the example's) against 2 Myr (levels 4), both with the same finest step of
# 0.125 Myr and today's default gravity (relative opening, theta 1.0, alpha 0.02).
# speed-SCo.yaml showed dt_max 2 within SCo's seed scatter at 2.2-2.5x less wall time;
# a cusp's centre asks for shorter steps (dt = eta sqrt(eps / |a|) ~1 Myr at SCu's
# centre), which the block levels must then supply.
#   gcstream suite plan examples/suites/speed-SCu.yaml --out suite-speed-SCu
#   gcstream suite run suite-speed-SCu --jobs 1 && gcstream suite collect suite-speed-SCu --segment-deg 5,10,20
#   gcstream suite compare suite-speed-SCu --reference dtmax1.0_levels3_seed1
Suite:
  name: speed-SCu
  seed: 2021
Base: ../SCu.yaml
# The tree, as these runs were made (auto took it until the fmm became its choice
# above Gravity:direct_max_particles); Set keeps it out of the run names.
Set:
  Gravity:solver: tree
Grid:
  Integration:dt_max: [1.0, 2.0]
  Integration:levels:
    per: [Integration:dt_max]
    values: {"1.0": [3], "2.0": [4]}
  Seed:value: [1]
