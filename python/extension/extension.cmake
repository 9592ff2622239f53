# The extension gcstream._gcstream (nanobind) and what the wheel installs: the module,
# the gcstream CLI (gcstream.run starts it as a child process) and the paper's
# populations (classify's default). Included by hook.cmake at the end of the root
# directory (a deferred call may not add a subdirectory), in the wheel build only.
find_package(Python 3.10 REQUIRED COMPONENTS Interpreter Development.Module)
if(NOT nanobind_DIR)
  execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir OUTPUT_VARIABLE nanobind_DIR
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
find_package(nanobind CONFIG REQUIRED)

nanobind_add_module(_gcstream NB_STATIC ${CMAKE_CURRENT_LIST_DIR}/module.cpp)
target_link_libraries(_gcstream PRIVATE gcstream_analysis gcstream_config gcstream_potential gcstream_io
                      nlohmann_json::nlohmann_json)

install(TARGETS _gcstream LIBRARY DESTINATION gcstream)
install(TARGETS gcstream RUNTIME DESTINATION gcstream/bin)
install(FILES ${PROJECT_SOURCE_DIR}/analysis/data/paper_populations.json DESTINATION gcstream/data)
