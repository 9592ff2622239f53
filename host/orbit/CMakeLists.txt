# Orbits in a fixed potential: the orbit integrator and the placement of a system on
# its host orbit.
gcstream_folder_library(orbit DEPENDS gcstream_potential gcstream_util)
