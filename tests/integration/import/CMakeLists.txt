# roomwise-import against a real server (tests/integration/import/import_e2e.sh).
add_test(NAME import_e2e
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/import_e2e.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(import_e2e PROPERTIES LABELS e2e TIMEOUT 180)
