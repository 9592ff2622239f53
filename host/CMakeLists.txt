# The engine: one static library per folder, linked to the folders its #includes name,
# so the library graph is the folder tree (host/run/ sits on top, with analysis/):
#
#   util        vectors, quadrature, random numbers, units.h (host/ root)
#   cl          OpenCL runtime and the embedded kernels
#   potential   -> io (the run config: a cycle, issue 12), util
#   orbit       -> potential, util
#   sim         -> cl, io (the run config: a cycle, issue 12), potential, util
#   ic          -> orbit, potential, sim, util
#   io          -> ic, sim, util
#   run         -> analysis, cl, ic, io, potential, sim
#   suite       -> ic, io, potential, util
#
# Every .cpp of a folder belongs to its library (GLOB with CONFIGURE_DEPENDS: a file
# added to a folder joins at the next build); a new folder needs its own
# CMakeLists.txt and a line below.

# gcstream_folder_library(NAME [DEPENDS target...]): the library gcstream_NAME of the
# calling folder's .cpp files. Includes are spelled from host/ ("sim/particles.h").
function(gcstream_folder_library name)
  cmake_parse_arguments(arg "" "" "DEPENDS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(gcstream_${name} STATIC ${sources})
  target_include_directories(gcstream_${name} PUBLIC ${PROJECT_SOURCE_DIR}/host)
  target_link_libraries(gcstream_${name} PUBLIC ${arg_DEPENDS})
  # sim and potential read the run config from io, which builds on them: until the
  # config has a folder of its own, the linker must see that cycle more than twice.
  set_target_properties(gcstream_${name} PROPERTIES LINK_INTERFACE_MULTIPLICITY 3)
endfunction()

foreach(folder util cl potential orbit sim ic io run suite)
  add_subdirectory(${folder})
endforeach()

# The engine without the run driver, for tools and tests that build their own set-ups.
add_library(gcstream_core INTERFACE)
target_link_libraries(gcstream_core INTERFACE gcstream_util gcstream_cl gcstream_potential gcstream_orbit gcstream_sim
                                              gcstream_ic gcstream_io)
