# The job format's page (docs/jobs.md) and its JSON Schema (docs/job.schema.json):
# every job of the repository conforms, the page's table names the schema's
# keys, the invalid ones of invalid_jobs.json are refused by the schema and
# by cgvk-run alike, and cgvk-run runs two jobs that use every key (on
# lavapipe; ctest -L docs; python3-jsonschema).
add_test(NAME docs.job_schema
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/job_schema_test.py --source-dir ${PROJECT_SOURCE_DIR}
          --cgvk-run $<TARGET_FILE:cgvk-run> --work ${CMAKE_CURRENT_BINARY_DIR}/job_schema)
set_tests_properties(docs.job_schema PROPERTIES LABELS docs ENVIRONMENT "${CGVK_TEST_ENV}" TIMEOUT 300)

# docs/effects.md's state table is the one grammar/effect_states.def gives.
add_test(NAME docs.effect_states
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/effect-states-table.py
          --def ${PROJECT_SOURCE_DIR}/grammar/effect_states.def --check ${PROJECT_SOURCE_DIR}/docs/effects.md)
set_tests_properties(docs.effect_states PROPERTIES LABELS docs)
