add_executable(roomwise_bench_allocator allocator_bench.cpp)
target_compile_definitions(roomwise_bench_allocator PRIVATE
  ROOMWISE_OFFICE_BUILDING="${CMAKE_CURRENT_SOURCE_DIR}/../../simulator/worlds/office/building.yaml")
target_link_libraries(roomwise_bench_allocator PRIVATE
  roomwise::services roomwise::allocator roomwise::planner roomwise::world roomwise::db
  roomwise::domain roomwise::warnings)
roomwise_add_bench(roomwise_bench_allocator)
