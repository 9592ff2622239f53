# Realisation scatter: examples/SCo.yaml (r_p = 1.0 kpc, v_t = +4.9 km/s, full
# resolution) with three seeds, so that a single run's f_GC, w, sigma_Lz and sigma_vlos
# can be read against the spread between realisations (~40 min each on 2 idle CPU cores).
#   gcstream suite plan examples/suites/SCo-seeds.yaml --out suite-SCo-seeds
#   gcstream suite run suite-SCo-seeds --jobs 1 && gcstream suite collect suite-SCo-seeds
# Seed:value in the grid replaces the seed a suite derives from its name. The third
# seed is the one SCo-rp1.yaml derives for its run SCo_rp1.0_vt4.9, which had this
# config while the example's defaults were geometric theta 0.9 (SCo-rp1 now follows
# the example's relative criterion at theta 1.0).
Suite:
  name: SCo-seeds
  seed: 2021
Base: ../SCo.yaml
# The tree, as these runs were made (auto took it until the fmm became its choice
# above Gravity:direct_max_particles); Set keeps it out of the run names.
Set:
  Gravity:solver: tree
Grid:
  # As measured (README): geometric theta 0.9, the defaults until issue 18's study.
  Gravity:opening: [geometric]
  Gravity:theta: [0.9]
  Seed:value: [1, 2, 92224491]
