add_executable(roomwise_agent_tests
  motion_test.cpp
  robot_core_test.cpp
  measurement_outbox_test.cpp
  odometry_test.cpp
  task_retry_test.cpp
)
target_link_libraries(roomwise_agent_tests PRIVATE roomwise::agent_core GTest::gtest_main roomwise::warnings)
include(GoogleTest)
gtest_discover_tests(roomwise_agent_tests PROPERTIES LABELS unit)
