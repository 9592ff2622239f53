# Catch2 tests under ctest; kernels run on the default OpenCL device (PoCL here).
find_package(Catch2 REQUIRED)
include(Catch)

add_library(gcstream_test_main STATIC support/test_main.cpp support/test_runtime.cpp support/force_check.cpp)
target_include_directories(gcstream_test_main PUBLIC ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(gcstream_test_main PUBLIC Catch2::Catch2 gcstream_core gcstream_analysis)

# One executable per area, as in host/ and analysis/.
function(gcstream_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE gcstream_test_main)
  catch_discover_tests(${name} PROPERTIES ENVIRONMENT "GCSTREAM_CACHE_DIR=${CMAKE_BINARY_DIR}/kernel-cache")
endfunction()

gcstream_test(test_cl cl/test_device.cpp cl/test_program.cpp)
gcstream_test(test_kernels kernels/test_direct.cpp kernels/test_leapfrog.cpp)
gcstream_test(test_sim sim/test_kepler.cpp sim/test_plummer.cpp)

gcstream_test(test_e2e e2e/test_cli.cpp)
target_link_libraries(test_e2e PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(test_e2e PRIVATE GCSTREAM_EXE="$<TARGET_FILE:gcstream>")
add_dependencies(test_e2e gcstream)
