# Whole-fleet benchmark: starts roomwise-server (embedded PostgreSQL), roomwise-sim and one
# roomwise-agent --count N process, and probes task-request latency with its own robot streams.
add_executable(roomwise_bench_fleet fleet_bench.cpp)
target_compile_definitions(roomwise_bench_fleet PRIVATE
  ROOMWISE_OFFICE_BUILDING="${CMAKE_CURRENT_SOURCE_DIR}/../../simulator/worlds/office/building.yaml"
  ROOMWISE_DOOR_SCHEDULE="${CMAKE_CURRENT_SOURCE_DIR}/../../simulator/worlds/office/door_schedule.yaml"
  ROOMWISE_SERVER_BIN="$<TARGET_FILE:roomwise_server>"
  ROOMWISE_SIM_BIN="$<TARGET_FILE:roomwise_sim>"
  ROOMWISE_AGENT_BIN="$<TARGET_FILE:roomwise_agent>")
target_link_libraries(roomwise_bench_fleet PRIVATE
  roomwise::proto roomwise::world roomwise::domain roomwise::services gRPC::grpc++
  roomwise::warnings)
add_dependencies(roomwise_bench_fleet roomwise_server roomwise_sim roomwise_agent)
roomwise_add_bench(roomwise_bench_fleet)
