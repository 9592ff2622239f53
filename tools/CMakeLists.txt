# The gcstream command line: one program, one file per subcommand.
file(GLOB GCSTREAM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(gcstream_cli STATIC ${GCSTREAM_CLI_SOURCES})
target_include_directories(gcstream_cli PUBLIC ${CMAKE_SOURCE_DIR}/tools)
target_link_libraries(gcstream_cli PUBLIC gcstream_run gcstream_core gcstream_analysis CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(gcstream gcstream.cpp)
target_link_libraries(gcstream PRIVATE gcstream_cli)

# `gcstream plot` finds the tools/plot_*.py scripts of this source tree.
set_source_files_properties(cli/cmd_plot.cpp PROPERTIES COMPILE_DEFINITIONS GCSTREAM_TOOLS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
