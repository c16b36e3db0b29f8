include(GoogleTest)
add_executable(roomwise_allocator_tests
  allocator_test.cpp
  chains_test.cpp
  cost_functions_test.cpp
  expected_policy_test.cpp
  fleet_assignment_test.cpp
  open_possibility_table_test.cpp
  weights_direction_test.cpp
)
target_link_libraries(roomwise_allocator_tests PRIVATE roomwise::allocator roomwise::warnings
  GTest::gtest GTest::gtest_main)
gtest_discover_tests(roomwise_allocator_tests PROPERTIES LABELS unit)
