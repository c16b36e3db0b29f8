add_library(roomwise_server_app
  active_prediction_source.cpp
  background_loop.cpp
  config.cpp
  dashboard_snapshot.cpp
  ground_truth.cpp
  malloc_tuning.cpp
  metrics.cpp
  operational_routes.cpp
  predictor_setup.cpp
  server_app.cpp
  sim_clock_start.cpp
)
target_include_directories(roomwise_server_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(roomwise_server_app PRIVATE
  ROOMWISE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ROOMWISE_WEB_DIR="${PROJECT_BINARY_DIR}/web/dist")
target_link_libraries(roomwise_server_app
  PUBLIC roomwise::api roomwise::gateway roomwise::services roomwise::db roomwise::planner
         roomwise::allocator roomwise::prediction roomwise::world roomwise::domain
         gRPC::grpc++ gRPC::grpc++_reflection yaml-cpp spdlog::spdlog absl::time absl::strings
  PRIVATE CLI11::CLI11 roomwise::warnings)
add_library(roomwise::server_app ALIAS roomwise_server_app)

add_executable(roomwise_server main.cpp)
set_target_properties(roomwise_server PROPERTIES OUTPUT_NAME roomwise-server)
target_link_libraries(roomwise_server PRIVATE roomwise::server_app roomwise::warnings)
