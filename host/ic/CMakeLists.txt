# Initial conditions: King clusters, Dehnen subhalos (Eddington and Jeans), Plummer
# spheres, and their placement on orbits.
gcstream_folder_library(ic DEPENDS gcstream_orbit gcstream_potential gcstream_util Threads::Threads)
