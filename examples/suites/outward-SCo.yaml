# Issue 32's hypothesis 4 (docs/paper-comparison.md): the GC launched on the radial line
# outward of the subhalo (Cluster:launch_direction outward) instead of a random direction
# in its orbital plane, on examples/SCo.yaml's three seeds of long-levels-SCo.yaml's
# long_levels 0 runs, so that seed N here and longlevels0_seedN there share everything but
# the launch direction. Compared in the scatter of those three seeds:
#   gcstream suite plan examples/suites/outward-SCo.yaml --out outward-SCo
#   gcstream suite run outward-SCo --jobs 1
#   gcstream suite collect outward-SCo --segment-deg 5,10
#   gcstream suite compare outward-SCo --reference longlevels0_seed1 --reference-suite suite-long-levels-SCo --scatter suite-long-levels-SCo
# ~8-10 min per run on 2 cores.
Suite:
  name: outward-SCo
  seed: 2021
Base: ../SCo.yaml
Set:
  Cluster:launch_direction: outward
Grid:
  Seed:value: [1, 2, 3]
