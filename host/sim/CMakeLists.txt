# Particle state on host and device, force solvers (direct, tree), the host field on
# the device, and the integrators (fixed and block steps).
# io: the run config (from_config of the solver and integrator settings); a cycle with io
# until the config moves to a folder of its own (issue 12).
gcstream_folder_library(sim DEPENDS gcstream_cl gcstream_io gcstream_potential gcstream_util)
