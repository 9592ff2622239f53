# External fields on the device: the interface with each field's own time-step limit,
# the host galaxy's tabulated field, and the time step about a moving centre.
gcstream_folder_library(external DEPENDS gcstream_cl gcstream_particles gcstream_potential gcstream_util)
