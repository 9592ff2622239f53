# Host-galaxy and analytic potentials on the host side (double precision), and the
# tables the device kernels interpolate.
gcstream_folder_library(potential DEPENDS gcstream_util)
