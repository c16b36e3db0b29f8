include(GoogleTest)
# The domain model's own rules (domain/): deadlines, the slot function, the clocks and the
# clearance map.
add_executable(roomwise_domain_tests missed_deadline_test.cpp week_slot_test.cpp clock_test.cpp
  clearance_map_test.cpp)
target_link_libraries(roomwise_domain_tests PRIVATE roomwise::domain roomwise::warnings
  GTest::gtest GTest::gtest_main Threads::Threads)
gtest_discover_tests(roomwise_domain_tests PROPERTIES LABELS unit)
