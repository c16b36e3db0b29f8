# What-if engine benchmark (issue 17): five simulated working days of a 10-robot fleet.
add_executable(roomwise_bench_whatif whatif_bench.cpp)
target_compile_definitions(roomwise_bench_whatif PRIVATE
  ROOMWISE_OFFICE_BUILDING="${CMAKE_CURRENT_SOURCE_DIR}/../../simulator/worlds/office/building.yaml"
  ROOMWISE_DOOR_SCHEDULE="${CMAKE_CURRENT_SOURCE_DIR}/../../simulator/worlds/office/door_schedule.yaml")
target_link_libraries(roomwise_bench_whatif PRIVATE roomwise::whatif_core roomwise::warnings)
roomwise_add_bench(roomwise_bench_whatif)
