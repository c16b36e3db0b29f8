# The fleet benchmark's pure parts (bench/fleet); built only with the benchmarks.
if(ROOMWISE_BUILD_BENCH)
  include(GoogleTest)
  add_executable(roomwise_fleet_soak_tests soak_verdict_test.cpp)
  target_link_libraries(roomwise_fleet_soak_tests PRIVATE roomwise::fleet_soak roomwise::warnings
    GTest::gtest GTest::gtest_main)
  gtest_discover_tests(roomwise_fleet_soak_tests PROPERTIES LABELS unit)
endif()
