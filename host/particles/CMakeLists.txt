# The particle state on the device (positions, velocities, masses, softenings in the
# run's order), uploaded from and downloaded to util/particles.h.
gcstream_folder_library(particles DEPENDS gcstream_cl gcstream_util)
