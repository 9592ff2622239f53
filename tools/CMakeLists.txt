# The gcstream command line: one program, one file per subcommand.
add_library(gcstream_cli STATIC
  cli/json_output.cpp
  cli/cmd_devices.cpp
  cli/cmd_bench.cpp
  cli/bench_direct.cpp
  cli/bench_host_field.cpp
  cli/cmd_run.cpp
  cli/cmd_potential.cpp
)
target_include_directories(gcstream_cli PUBLIC ${CMAKE_SOURCE_DIR}/tools)
target_link_libraries(gcstream_cli PUBLIC gcstream_core gcstream_analysis CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(gcstream gcstream.cpp)
target_link_libraries(gcstream PRIVATE gcstream_cli)
