# Stream observables and diagnostics: knows particles, not OpenCL queues -- except
# linalg_clblast.cpp, the device path of Linalg, which is handed a context and queue.
add_library(gcstream_analysis STATIC
  energy.cpp centre.cpp
  linalg.cpp linalg_clblast.cpp
  observer.cpp run_host.cpp stream_frame.cpp remnant.cpp track.cpp statistics.cpp decomposition.cpp wraps.cpp profiles.cpp
  stream_analysis.cpp time_series.cpp
  population.cpp population_sampler.cpp population_classify.cpp population_table.cpp)
target_include_directories(gcstream_analysis PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/host)
target_link_libraries(gcstream_analysis PUBLIC gcstream_core clblast)
