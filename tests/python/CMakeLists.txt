# Interoperability tests that use the real Python packages (pynbody, yt, astropy, gala,
# pandas) from the virtual environment that tools/setup creates
# (tests/python/requirements.txt), and the gcstream package it installs there.
# Without that environment the tests are not registered (and CMake says so); with it,
# a missing package is a failing test.
set(GCSTREAM_PYTHON_VENV "${CMAKE_BINARY_DIR}/python-venv" CACHE PATH
    "Python virtual environment for tests/python (made by tools/setup)")

add_executable(observer_dump observer_dump.cpp)
target_link_libraries(observer_dump PRIVATE gcstream_analysis)

set(venv_python "${GCSTREAM_PYTHON_VENV}/bin/python")
if(EXISTS "${venv_python}")
  add_test(NAME python.snapshots_pynbody_yt
           COMMAND "${venv_python}" "${CMAKE_CURRENT_SOURCE_DIR}/test_snapshots_pynbody_yt.py" $<TARGET_FILE:gcstream>)
  add_test(NAME python.frames_astropy
           COMMAND "${venv_python}" "${CMAKE_CURRENT_SOURCE_DIR}/test_frames_astropy.py" $<TARGET_FILE:observer_dump>)
  # analyze --export's ICRS columns and the frame's "icrs" record against astropy.
  add_test(NAME python.export_icrs
           COMMAND "${venv_python}" "${CMAKE_CURRENT_SOURCE_DIR}/test_export_icrs.py" $<TARGET_FILE:gcstream>)
  add_test(NAME python.convert_roundtrip
           COMMAND "${venv_python}" "${CMAKE_CURRENT_SOURCE_DIR}/test_convert.py" $<TARGET_FILE:gcstream>)
  add_test(NAME python.snapshot_units_yt
           COMMAND "${venv_python}" "${CMAKE_CURRENT_SOURCE_DIR}/test_snapshot_units_yt.py" $<TARGET_FILE:gcstream>)
  # The gcstream package (python/; tools/setup installs it into the venv) against the CLI,
  # and docs/python.md's worked example.
  add_test(NAME python.package
           COMMAND "${venv_python}" "${CMAKE_CURRENT_SOURCE_DIR}/test_package.py" $<TARGET_FILE:gcstream>)
  add_test(NAME python.docs_example
           COMMAND "${venv_python}" "${CMAKE_CURRENT_SOURCE_DIR}/test_docs_example.py" $<TARGET_FILE:gcstream>)
  set_tests_properties(python.snapshots_pynbody_yt python.frames_astropy python.export_icrs python.convert_roundtrip
                       python.snapshot_units_yt python.package python.docs_example PROPERTIES
                       ENVIRONMENT "GCSTREAM_CACHE_DIR=${CMAKE_BINARY_DIR}/kernel-cache;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
                       TIMEOUT 300 LABELS python)  # CI's PoCL pass only (tools/ci-passes)
else()
  message(STATUS "tests/python not registered: no ${venv_python} (tools/setup creates it)")
endif()
