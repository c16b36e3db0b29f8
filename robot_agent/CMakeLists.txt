# The robot agent (docs/agent.md): a pure core for tests and the roomwise-agent binary.
add_library(roomwise_agent_core
  battery_model.cpp
  door_sensing.cpp
  measurement_outbox.cpp
  motion.cpp
  navigation_timer.cpp
  odometry.cpp
  robot_core.cpp
  task_proto.cpp
  task_retry.cpp
)
target_include_directories(roomwise_agent_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(roomwise_agent_core
  PUBLIC roomwise::sim_common roomwise::domain absl::status absl::str_format
  PRIVATE roomwise::warnings)
add_library(roomwise::agent_core ALIAS roomwise_agent_core)

add_executable(roomwise_agent main.cpp robot_session.cpp)
set_target_properties(roomwise_agent PROPERTIES OUTPUT_NAME roomwise-agent)
target_link_libraries(roomwise_agent PRIVATE roomwise::agent_core roomwise::sim_common roomwise::proto
  spdlog::spdlog Threads::Threads roomwise::warnings)
