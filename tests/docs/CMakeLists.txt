# The README and docs/ kept true by tests (docs/development.md#the-documentations-checks).
# All run by the Debian /usr/bin/python3 with the standard library only.
#   docs.main_job_run      runs the main job as the README's first command does (a fixture)
#   docs.readme_main_job   README's main-job block against that output, within tolerances
#   docs.readme_commands   README's quick command blocks run as written, --help for the long
#   docs.links             relative links of README.md and docs/*.md resolve; README <= 250 lines
# The first three exit 77 (skipped) under GCSTREAM_DEVICE or GCSTREAM_KERNEL_PROFILE: they
# belong to CI's PoCL pass, not to tools/ci-passes' other runtimes.
set(docs_python /usr/bin/python3)
set(main_job_work ${CMAKE_CURRENT_BINARY_DIR}/main-job)
set(docs_env "GCSTREAM_CACHE_DIR=${CMAKE_BINARY_DIR}/kernel-cache;POCL_SIGFPE_HANDLER=0;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")

add_test(NAME docs.main_job_run
         COMMAND ${docs_python} ${CMAKE_CURRENT_SOURCE_DIR}/readme_main_job.py run
                 --gcstream $<TARGET_FILE:gcstream> --work ${main_job_work})
add_test(NAME docs.readme_main_job
         COMMAND ${docs_python} ${CMAKE_CURRENT_SOURCE_DIR}/readme_main_job.py check
                 --readme ${CMAKE_SOURCE_DIR}/README.md --output ${main_job_work}/output.txt)
add_test(NAME docs.readme_commands
         COMMAND ${docs_python} ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.py
                 --readme ${CMAKE_SOURCE_DIR}/README.md --gcstream $<TARGET_FILE:gcstream>
                 --main-job ${main_job_work}/gcstream-demo)
add_test(NAME docs.links COMMAND ${docs_python} ${CMAKE_CURRENT_SOURCE_DIR}/doc_links.py ${CMAKE_SOURCE_DIR})

set_tests_properties(docs.main_job_run PROPERTIES FIXTURES_SETUP readme_main_job TIMEOUT 600)
set_tests_properties(docs.readme_main_job docs.readme_commands PROPERTIES FIXTURES_REQUIRED readme_main_job)
set_tests_properties(docs.readme_main_job PROPERTIES TIMEOUT 60)
set_tests_properties(docs.readme_commands PROPERTIES TIMEOUT 600)
set_tests_properties(docs.main_job_run docs.readme_main_job docs.readme_commands docs.links PROPERTIES
                     ENVIRONMENT "${docs_env}" SKIP_RETURN_CODE 77 LABELS docs)
