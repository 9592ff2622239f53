# A real subset of Table 1 at full resolution: the small cored subhalo at r_p = 1.0 kpc
# with v_t = +-2.9 and +-4.9 km/s (4 runs of examples/SCo.yaml, ~10 min each on 2 idle CPU cores with
# auto's fmm (SCo 602 s on 2026-12-24, a 2-core AMD EPYC), ~50 min with the tree, which
# made the first table of them):
# the same names, seeds and configs as these runs in paper-table1.yaml, so that their
# run directories can be copied into a planned Table 1 suite, which then skips them.
#   gcstream suite plan examples/suites/SCo-rp1.yaml --out suite-SCo-rp1
#   gcstream suite run suite-SCo-rp1 --jobs 1 && gcstream suite collect suite-SCo-rp1
Suite:
  name: SCo-rp1
  seed: 2021
Base: ../SCo.yaml
Grid:
  Subhalo:model: [SCo]
  Cluster:r_p: [1.0]
  Cluster:v_t: [-4.9, -2.9, 2.9, 4.9]
