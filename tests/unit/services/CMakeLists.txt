include(GoogleTest)
add_executable(roomwise_services_tests
  claim_reservations_test.cpp
  measurement_admission_test.cpp
  snapshot_cache_test.cpp
)
target_link_libraries(roomwise_services_tests PRIVATE roomwise::services roomwise::warnings
  GTest::gtest GTest::gtest_main)
gtest_discover_tests(roomwise_services_tests PROPERTIES LABELS unit)
