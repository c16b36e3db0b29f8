# Each binary refuses unknown flags (no network: they fail while parsing).
add_test(NAME unknown_flags
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unknown_flags.sh ${PROJECT_BINARY_DIR})
set_tests_properties(unknown_flags PROPERTIES LABELS unit TIMEOUT 60)
