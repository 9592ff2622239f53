# Particle state on the device, force solvers (direct, tree, fmm), the host field on
# the device, and the integrators (fixed and block steps). config: from_config of the
# solver and integrator settings; io: the block-step integrator's checkpoint state.
gcstream_folder_library(sim DEPENDS gcstream_cl gcstream_config gcstream_io gcstream_potential gcstream_util)
