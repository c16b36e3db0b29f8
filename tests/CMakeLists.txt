# Debian's python3 (with python3-prometheus-client, -scipy, -pandas, -matplotlib from
# scripts/install-deps), not whatever python3 comes first on PATH.
find_program(ROOMWISE_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_subdirectory(unit)
add_subdirectory(integration)

# libFuzzer targets (tests/fuzz, their own clang project): built in a separate folder and run
# briefly on every `make test`; `make fuzz` runs them longer. Fails, never skips, without clang.
option(ROOMWISE_FUZZ_SMOKE "Build and briefly run the fuzz targets in CTest" ON)
set(ROOMWISE_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs in CTest")
if(ROOMWISE_FUZZ_SMOKE)
  add_test(NAME fuzz_smoke
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run.sh ${CMAKE_BINARY_DIR}/fuzz ${ROOMWISE_FUZZ_SECONDS})
  # Serial: its build takes both cores, which would slow the timed e2e tests beside it.
  set_tests_properties(fuzz_smoke PROPERTIES LABELS fuzz TIMEOUT 900 RUN_SERIAL TRUE)
endif()
