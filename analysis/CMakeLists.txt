# Stream observables and diagnostics: knows particles, not OpenCL queues.
add_library(gcstream_analysis STATIC energy.cpp centre.cpp)
target_include_directories(gcstream_analysis PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/host)
