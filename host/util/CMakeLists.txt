# What every folder shares: Vec3, the host Particles, quadrature, the seeded Rng, round_up,
# median; the unit system (host/units.h) comes with it. Depends on nothing.
gcstream_folder_library(util)
