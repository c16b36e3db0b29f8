add_executable(roomwise_bench_planner planner_bench.cpp)
target_compile_definitions(roomwise_bench_planner PRIVATE
  ROOMWISE_OFFICE_BUILDING="${CMAKE_CURRENT_SOURCE_DIR}/../../simulator/worlds/office/building.yaml")
target_link_libraries(roomwise_bench_planner PRIVATE roomwise::planner roomwise::world roomwise::warnings)
roomwise_add_bench(roomwise_bench_planner)
