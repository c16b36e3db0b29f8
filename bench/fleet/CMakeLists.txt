# Whole-fleet benchmark: starts roomwise-server (embedded PostgreSQL), roomwise-sim and one
# roomwise-agent --count N process, and probes task-request latency with its own robot streams.
# The soak's verdict (RSS growth beside the pending backlog), a library so tests/unit/fleet reaches it.
add_library(roomwise_fleet_soak soak_verdict.cpp)
add_library(roomwise::fleet_soak ALIAS roomwise_fleet_soak)
target_include_directories(roomwise_fleet_soak PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(roomwise_fleet_soak PRIVATE roomwise::warnings)

add_executable(roomwise_bench_fleet fleet_bench.cpp)
target_compile_definitions(roomwise_bench_fleet PRIVATE
  ROOMWISE_OFFICE_BUILDING="${CMAKE_CURRENT_SOURCE_DIR}/../../simulator/worlds/office/building.yaml"
  ROOMWISE_DOOR_SCHEDULE="${CMAKE_CURRENT_SOURCE_DIR}/../../simulator/worlds/office/door_schedule.yaml"
  ROOMWISE_SERVER_BIN="$<TARGET_FILE:roomwise_server>"
  ROOMWISE_SIM_BIN="$<TARGET_FILE:roomwise_sim>"
  ROOMWISE_AGENT_BIN="$<TARGET_FILE:roomwise_agent>")
target_link_libraries(roomwise_bench_fleet PRIVATE
  roomwise::fleet_soak roomwise::proto roomwise::world roomwise::domain roomwise::services gRPC::grpc++
  absl::time roomwise::warnings)
add_dependencies(roomwise_bench_fleet roomwise_server roomwise_sim roomwise_agent)
roomwise_add_bench(roomwise_bench_fleet)
