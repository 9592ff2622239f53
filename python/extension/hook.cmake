# Included right after project(gcstream) when scikit-build-core configures the
# repository for the wheel (python/pyproject.toml sets CMAKE_PROJECT_gcstream_INCLUDE,
# CMake's documented hook for it): once the root CMakeLists.txt has defined the
# libraries and the CLI, extension.cmake adds the module and the wheel's install rules.
# The project's own build (build/, tools/setup) never includes it.
# (EVAL: the path expanded now; a deferred call's arguments are expanded when it runs.)
cmake_language(EVAL CODE "cmake_language(DEFER CALL include [[${CMAKE_CURRENT_LIST_DIR}/extension.cmake]])")
