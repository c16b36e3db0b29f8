# The agent's gRPC session against a scripted RobotLink server in the test process (no
# database; label e2e as it runs the real session over loopback TCP).
add_executable(roomwise_agent_session_tests
  result_resend_test.cpp
  ${PROJECT_SOURCE_DIR}/robot_agent/robot_session.cpp
)
target_link_libraries(roomwise_agent_session_tests PRIVATE roomwise::agent_core roomwise::sim_common
  roomwise::proto spdlog::spdlog GTest::gtest_main Threads::Threads roomwise::warnings)
add_test(NAME agent_session_e2e COMMAND roomwise_agent_session_tests)
set_tests_properties(agent_session_e2e PROPERTIES LABELS e2e TIMEOUT 60)

# The agent's flag names (no network): ROOMWISE_SPEED is not its driving speed.
add_test(NAME agent_flags
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/agent_flags.sh ${PROJECT_BINARY_DIR})
set_tests_properties(agent_flags PROPERTIES LABELS unit TIMEOUT 30)
