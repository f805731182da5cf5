# The job format's page (docs/jobs.md) and its JSON Schema (docs/job.schema.json):
# every job of the repository conforms, and the invalid ones of
# invalid_jobs.json are refused by the schema and by cgvk-run alike
# (ctest -L docs; python3-jsonschema).
add_test(NAME docs.job_schema
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/job_schema_test.py --source-dir ${PROJECT_SOURCE_DIR}
          --cgvk-run $<TARGET_FILE:cgvk-run> --work ${CMAKE_CURRENT_BINARY_DIR}/job_schema)
set_tests_properties(docs.job_schema PROPERTIES LABELS docs TIMEOUT 300)
