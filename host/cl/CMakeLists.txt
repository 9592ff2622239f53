# The OpenCL runtime: devices, programs, buffers, kernel profiles, and the kernels of
# kernels/*.cl embedded as strings at build time. Depends on OpenCL only.
file(GLOB GCSTREAM_KERNEL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/kernels/*.cl)
gcstream_embed_kernels(${CMAKE_BINARY_DIR}/generated/embedded_kernels.cpp ${GCSTREAM_KERNEL_SOURCES})

gcstream_folder_library(cl DEPENDS OpenCL::OpenCL)
target_sources(gcstream_cl PRIVATE ${CMAKE_BINARY_DIR}/generated/embedded_kernels.cpp)
target_compile_definitions(gcstream_cl PUBLIC CL_TARGET_OPENCL_VERSION=300)
