# Particle state on host and device, force solvers (direct, tree), the host field on
# the device, and the integrators (fixed and block steps).
gcstream_folder_library(sim DEPENDS gcstream_cl gcstream_potential gcstream_util)
