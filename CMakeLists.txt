cmake_minimum_required(VERSION 3.18)
project(gcstream VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GCSTREAM_BUILD_TESTS "Build the Catch2 test suite" ON)

# Every dependency comes from the system (Debian packages installed by tools/setup);
# nothing is downloaded at build time.
find_package(OpenCL REQUIRED)
find_package(OpenCLHeadersCpp CONFIG QUIET)  # C++ bindings (opencl-clhpp-headers)
find_package(CLBlast CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Threads REQUIRED)

option(GCSTREAM_WERROR "Treat compiler warnings as errors (CI: tools/setup --werror)" OFF)
add_compile_options(-Wall -Wextra)
if(GCSTREAM_WERROR)
  add_compile_options(-Werror)
endif()

include(cmake/EmbedKernels.cmake)
configure_file(host/version.h.in ${CMAKE_BINARY_DIR}/generated/gcstream_version.h @ONLY)

add_subdirectory(host)
add_subdirectory(analysis)
add_subdirectory(tools)

if(GCSTREAM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
