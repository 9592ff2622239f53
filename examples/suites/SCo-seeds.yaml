# Realisation scatter: examples/SCo.yaml (r_p = 1.0 kpc, v_t = +4.9 km/s, full
# resolution) with three seeds, so that a single run's f_GC, w, sigma_Lz and sigma_vlos
# can be read against the spread between realisations (~50 min each on 2 idle CPU cores).
#   gcstream suite plan examples/suites/SCo-seeds.yaml --out suite-SCo-seeds
#   gcstream suite run suite-SCo-seeds --jobs 1 && gcstream suite collect suite-SCo-seeds
# Seed:value in the grid replaces the seed a suite derives from its name.
Suite:
  name: SCo-seeds
  seed: 2021
Base: ../SCo.yaml
Grid:
  Seed:value: [1, 2, 3]
