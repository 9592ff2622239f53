# Self-gravity: the force-solver interface, the direct sum, the octree (build,
# primitives, particle-cell walk) and the cell-cell (fmm) solver, the double-precision
# host reference, and the one auto rule that picks a solver (config: Gravity:*).
gcstream_folder_library(gravity DEPENDS gcstream_cl gcstream_config gcstream_io gcstream_particles gcstream_util)
