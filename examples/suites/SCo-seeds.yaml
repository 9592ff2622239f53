# Realisation scatter: examples/SCo.yaml (r_p = 1.0 kpc, v_t = +4.9 km/s, full
# resolution) with three seeds, so that a single run's f_GC, w, sigma_Lz and sigma_vlos
# can be read against the spread between realisations (~40 min each on 2 idle CPU cores).
#   gcstream suite plan examples/suites/SCo-seeds.yaml --out suite-SCo-seeds
#   gcstream suite run suite-SCo-seeds --jobs 1 && gcstream suite collect suite-SCo-seeds
# Seed:value in the grid replaces the seed a suite derives from its name. The third
# seed is the one SCo-rp1.yaml derives for its run SCo_rp1.0_vt4.9, which is the same
# config: that finished run directory can be copied in as runs/seed92224491 (its
# config.yaml kept from this plan), and the suite skips it.
Suite:
  name: SCo-seeds
  seed: 2021
Base: ../SCo.yaml
Grid:
  Seed:value: [1, 2, 92224491]
