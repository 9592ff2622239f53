# The paper's grid (Malhan, Valluri & Freese 2021, Table 1; docs/physics.md#table1): the four
# subhalo models at r_p = 0.5 and 1.0 kpc with each row's launch speeds v_t, 104 runs of
# examples/SCo.yaml's set-up (the paper's resolution: DM particles of 750 Msun, 1e4 GC
# stars of 5 Msun; 8 Gyr with block steps and auto's solver, the fmm). Each run's Subhalo mass,
# r0 and gamma come from its model's preset. Table 1's v_t lists are those of
# config/subhalo_presets (`gcstream table1` prints them), signed: v_t > 0 prograde.
Suite:
  name: paper-table1
  seed: 2021
Base: ../SCo.yaml
Grid:
  Subhalo:model: [SCu, SCo, LCu, LCo]
  Cluster:r_p: [0.5, 1.0]
  Cluster:v_t: table1
