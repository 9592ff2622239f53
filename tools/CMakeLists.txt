# The gcstream command line: one program, one file per subcommand.
file(GLOB GCSTREAM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(gcstream_cli STATIC ${GCSTREAM_CLI_SOURCES})
target_include_directories(gcstream_cli PUBLIC ${CMAKE_SOURCE_DIR}/tools)
target_link_libraries(gcstream_cli PUBLIC gcstream_suite gcstream_run gcstream_core gcstream_analysis CLI11::CLI11 nlohmann_json::nlohmann_json)
# Where the tools/*.py scripts and analysis/data/ are found (set at build time so it does not depend on the working directory).
target_compile_definitions(gcstream_cli PRIVATE GCSTREAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(gcstream gcstream.cpp)
target_link_libraries(gcstream PRIVATE gcstream_cli)
