# The integrators: leapfrog kernels, fixed steps and block steps, and the force sum both
# kick with (self-gravity plus external field); config: Integration:*; io: the block
# steps' checkpoint state.
gcstream_folder_library(integrate DEPENDS gcstream_cl gcstream_config gcstream_external gcstream_gravity gcstream_io
                        gcstream_particles gcstream_util)
