# Stream observables, diagnostics and population statistics: knows particles, not
# OpenCL queues -- except linalg_clblast.cpp, the device path of Linalg, which is handed
# a context and queue. Every .cpp here belongs to it (GLOB with CONFIGURE_DEPENDS).
# Depends on host/ io (snapshots), potential (the observer's host), cl and util
# (particles), suite (a suite's manifest and run states, for its results table:
# suite_results.h), and on CLBlast and nlohmann_json (the reports' JSON).
file(GLOB GCSTREAM_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gcstream_analysis STATIC ${GCSTREAM_ANALYSIS_SOURCES})
# Position-independent, as host/'s libraries: the Python extension links them.
set_target_properties(gcstream_analysis PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(gcstream_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gcstream_analysis PUBLIC gcstream_io gcstream_potential gcstream_cl gcstream_suite gcstream_util clblast
                      nlohmann_json::nlohmann_json)
