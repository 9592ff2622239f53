# Host-galaxy and analytic potentials on the host side (double precision), and the
# tables the device kernels interpolate.
# io: the run config (make_host_galaxy); a cycle with io until the config moves to a
# folder of its own (issue 12).
gcstream_folder_library(potential DEPENDS gcstream_io gcstream_util)
