# The engine: OpenCL runtime, particle state, force solvers, integrators, set-up.

# OpenCL C sources are embedded into the binary as strings at build time.
file(GLOB GCSTREAM_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/kernels/*.cl)
gcstream_embed_kernels(${CMAKE_BINARY_DIR}/generated/embedded_kernels.cpp ${GCSTREAM_KERNEL_SOURCES})

# Every .cpp below host/ belongs to the engine library (one concern per file).
file(GLOB_RECURSE GCSTREAM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER GCSTREAM_CORE_SOURCES EXCLUDE REGEX "/host/(run|suite)/")
add_library(gcstream_core STATIC ${GCSTREAM_CORE_SOURCES} ${CMAKE_BINARY_DIR}/generated/embedded_kernels.cpp)
target_include_directories(gcstream_core PUBLIC ${CMAKE_SOURCE_DIR}/host ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(gcstream_core PUBLIC CL_TARGET_OPENCL_VERSION=300)
target_include_directories(gcstream_core PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(gcstream_core PUBLIC OpenCL::OpenCL Threads::Threads ${HDF5_C_LIBRARIES} yaml-cpp)

# The run driver (host/run/): the engine plus the analysis library (diagnostics).
file(GLOB GCSTREAM_RUN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/run/*.cpp)
add_library(gcstream_run STATIC ${GCSTREAM_RUN_SOURCES})
target_link_libraries(gcstream_run PUBLIC gcstream_core gcstream_analysis nlohmann_json::nlohmann_json)

# Suites (host/suite/): grids of runs, their plan, the local and Slurm executors.
file(GLOB GCSTREAM_SUITE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/suite/*.cpp)
add_library(gcstream_suite STATIC ${GCSTREAM_SUITE_SOURCES})
target_link_libraries(gcstream_suite PUBLIC gcstream_run nlohmann_json::nlohmann_json)
