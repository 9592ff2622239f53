# Catch2 tests under ctest; kernels run on the default OpenCL device (PoCL here).
find_package(Catch2 REQUIRED)
include(Catch)

add_library(gcstream_test_main STATIC support/test_main.cpp support/test_runtime.cpp support/force_check.cpp
            support/ftz_driver.cpp)
target_include_directories(gcstream_test_main PUBLIC ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(gcstream_test_main PUBLIC Catch2::Catch2 gcstream_core gcstream_analysis)

# ctest splits a discovered test's name at ';', and each half then runs nothing and passes.
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(file ${test_sources})
  file(STRINGS ${file} split_names REGEX "TEST_CASE\\(\"[^\"]*;")
  if(split_names)
    message(FATAL_ERROR "${file}: a TEST_CASE name holds ';', which ctest would split into tests that run nothing")
  endif()
endforeach()

# One executable per area, as in host/ and analysis/.
function(gcstream_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE gcstream_test_main)
  # POCL_SIGFPE_HANDLER=0: PoCL's handler would silently skip integer division faults.
  # Labelled by program, so that CI passes can pick areas (ctest -L test_kernels).
  catch_discover_tests(${name} PROPERTIES ENVIRONMENT "GCSTREAM_CACHE_DIR=${CMAKE_BINARY_DIR}/kernel-cache"
                       ENVIRONMENT_MODIFICATION "POCL_SIGFPE_HANDLER=set:0" LABELS ${name})
endfunction()

# One test program per folder: tests/<area>/*.cpp -> test_<area>.
foreach(area cl kernels config sim potential orbit ic tree io analysis run suite)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(sources)
    gcstream_test(test_${area} ${sources})
  endif()
endforeach()

target_link_libraries(test_sim PRIVATE gcstream_run)  # the run's force-reference choice
target_link_libraries(test_run PRIVATE gcstream_run)  # the run driver's parts (progress)
target_link_libraries(test_suite PRIVATE gcstream_suite)

gcstream_test(test_e2e e2e/test_cli.cpp e2e/test_restart.cpp e2e/test_run_status.cpp e2e/test_population_cli.cpp
              e2e/test_run_host_galaxy.cpp)
target_link_libraries(test_e2e PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(test_e2e PRIVATE GCSTREAM_EXE="$<TARGET_FILE:gcstream>" GCSTREAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(test_e2e gcstream)

# Every anchor of docs/physics.md that the sources cite exists, and nothing cites the physics
# from outside the repository.
add_test(NAME docs.physics_anchors COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
         -P ${CMAKE_SOURCE_DIR}/cmake/CheckDocAnchors.cmake)

# Each folder of host/ and analysis/ links exactly the folders it includes from, and
# those links form no cycle: the library graph is the folder tree.
add_test(NAME layout.folder_dependencies COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
         -P ${CMAKE_SOURCE_DIR}/cmake/CheckFolderDeps.cmake)

# Suites end to end: plans, the local executor and a real single-node Slurm.
gcstream_test(test_suite_e2e e2e/test_suite_cli.cpp e2e/test_suite_run.cpp e2e/test_suite_seeds.cpp e2e/test_suite_locks.cpp e2e/test_suite_pick.cpp
              e2e/test_run_writers.cpp)
target_link_libraries(test_suite_e2e PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(test_suite_e2e PRIVATE GCSTREAM_EXE="$<TARGET_FILE:gcstream>" GCSTREAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(test_suite_e2e gcstream)

# The suite fault drill (tools/suite-fault-drill): runs killed, the executor killed, a status
# truncated, a second executor refused; every final state bitwise an undisturbed suite's.
# Suite machinery only: CI runs it in the PoCL pass (tools/ci-passes leaves it out of the others).
add_test(NAME suite.fault_drill COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/suite-fault-drill
         --gcstream $<TARGET_FILE:gcstream> --seed 3 --kills 4)
set_tests_properties(suite.fault_drill PROPERTIES LABELS fault_drill TIMEOUT 900
                     ENVIRONMENT "GCSTREAM_CACHE_DIR=${CMAKE_BINARY_DIR}/kernel-cache;POCL_SIGFPE_HANDLER=0")

# The published populations of the paper comparison (docs/results/, tools/paper-comparison)
# are what gcstream population gives again on the published tables, number for number.
add_test(NAME results.published_fits COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/results/check_published_fits.py
         $<TARGET_FILE:gcstream> ${CMAKE_SOURCE_DIR}/docs/results)
set_tests_properties(results.published_fits PROPERTIES TIMEOUT 300)

# pynbody, yt, astropy and gala on gcstream's outputs (tests/python/CMakeLists.txt).
add_subdirectory(python)

# The README's main-job block, its commands and the docs' links (tests/docs/CMakeLists.txt).
add_subdirectory(docs)
