# The engine: one static library per folder, linked to the folders its #includes name,
# so the library graph is the folder tree, without cycles (host/run/ sits on top, with
# analysis/; cmake/CheckFolderDeps.cmake checks both):
#
#   util        vectors, particles, quadrature, random numbers, units.h (host/ root)
#   cl          OpenCL runtime and the embedded kernels
#   config      the run config: parameter schema, restart rules, the paper's presets
#   io          -> util
#   potential   -> config, util
#   orbit       -> potential, util
#   particles   -> cl, util
#   gravity     -> cl, config, particles, util
#   external    -> cl, particles, potential, util
#   integrate   -> cl, config, external, gravity, io, particles, util
#   ic          -> orbit, potential, util
#   suite       -> config, io, potential, util
#   (analysis   -> cl, io, potential, suite, util)
#   run         -> analysis, cl, config, external, gravity, ic, integrate, io, particles,
#                  potential, util
#
# Every .cpp of a folder belongs to its library (GLOB with CONFIGURE_DEPENDS: a file
# added to a folder joins at the next build); a new folder needs its own
# CMakeLists.txt and a line below.

# gcstream_folder_library(NAME [DEPENDS target...]): the library gcstream_NAME of the
# calling folder's .cpp files. Includes are spelled from host/ ("util/particles.h").
# Position-independent (as analysis/ is), so that one build of the libraries serves the
# CLI and the Python extension (python/, a shared module that links them).
function(gcstream_folder_library name)
  cmake_parse_arguments(arg "" "" "DEPENDS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(gcstream_${name} STATIC ${sources})
  set_target_properties(gcstream_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(gcstream_${name} PUBLIC ${PROJECT_SOURCE_DIR}/host)
  target_link_libraries(gcstream_${name} PUBLIC ${arg_DEPENDS})
endfunction()

foreach(folder util cl config io potential orbit particles gravity external integrate ic run suite)
  add_subdirectory(${folder})
endforeach()

# The engine without the run driver, for tools and tests that build their own set-ups.
add_library(gcstream_core INTERFACE)
target_link_libraries(gcstream_core INTERFACE gcstream_util gcstream_cl gcstream_config gcstream_io gcstream_potential
                                              gcstream_orbit gcstream_particles gcstream_gravity gcstream_external
                                              gcstream_integrate gcstream_ic)
