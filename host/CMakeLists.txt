# The engine: OpenCL runtime, particle state, force solvers, integrators, set-up.

# OpenCL C sources are embedded into the binary as strings at build time.
file(GLOB GCSTREAM_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/kernels/*.cl)
gcstream_embed_kernels(${CMAKE_BINARY_DIR}/generated/embedded_kernels.cpp ${GCSTREAM_KERNEL_SOURCES})

add_library(gcstream_core STATIC
  cl/error.cpp
  cl/device.cpp
  cl/runtime.cpp
  cl/binary_cache.cpp
  cl/program_builder.cpp
  cl/device_array.cpp
  cl/embedded_kernels.cpp
  ${CMAKE_BINARY_DIR}/generated/embedded_kernels.cpp
  sim/device_particles.cpp
  sim/direct_solver.cpp
  sim/direct_reference.cpp
  sim/leapfrog.cpp
  sim/fixed_step.cpp
  ic/plummer.cpp
  potential/potential.cpp
)
target_include_directories(gcstream_core PUBLIC ${CMAKE_SOURCE_DIR}/host ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(gcstream_core PUBLIC CL_TARGET_OPENCL_VERSION=300)
target_link_libraries(gcstream_core PUBLIC OpenCL::OpenCL Threads::Threads)
