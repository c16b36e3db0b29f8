add_executable(roomwise_bench_ingest ingest_bench.cpp)
target_compile_definitions(roomwise_bench_ingest PRIVATE
  ROOMWISE_OFFICE_BUILDING="${CMAKE_CURRENT_SOURCE_DIR}/../../simulator/worlds/office/building.yaml")
target_link_libraries(roomwise_bench_ingest PRIVATE
  roomwise::db roomwise::world roomwise::domain roomwise::warnings)
roomwise_add_bench(roomwise_bench_ingest)
