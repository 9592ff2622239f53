# Host-galaxy and analytic potentials on the host side (double precision), and the
# tables the device kernels interpolate. config: make_host_galaxy reads the run config.
gcstream_folder_library(potential DEPENDS gcstream_config gcstream_util)
