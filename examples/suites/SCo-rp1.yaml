# A real subset of Table 1 at full resolution: the small cored subhalo at r_p = 1.0 kpc
# with v_t = +-2.9 and +-4.9 km/s (runs of examples/SCo.yaml, whose seed is 1), and two
# more realisations (seeds 2 and 3) of examples/SCo.yaml itself (v_t = +4.9) for the
# scatter between realisations: 6 runs, ~1.5 h each on 2 CPU cores (AMD EPYC, PoCL).
#   gcstream suite plan examples/suites/SCo-rp1.yaml --out suite-SCo-rp1
#   gcstream suite run suite-SCo-rp1 --jobs 1 && gcstream suite collect suite-SCo-rp1
# Interrupted runs continue from their checkpoints at the next `suite run`.
Suite:
  name: SCo-rp1
  seed: 2021
Base: ../SCo.yaml
Grid:
  Subhalo:model: [SCo]
  Cluster:r_p: [1.0]
  Cluster:v_t: [-4.9, -2.9, 2.9, 4.9]
  Seed:value:  # seeds in the grid replace the ones a suite derives from run names
    per: [Cluster:v_t]
    values: {"-4.9": [1], "-2.9": [1], "2.9": [1], "4.9": [1, 2, 3]}
