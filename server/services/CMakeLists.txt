add_library(roomwise_services
  claim_reservations.cpp
  dispatcher.cpp
  snapshot_cache.cpp
  task_submission.cpp
  fleet_recorder.cpp
  measurement_clock_check.cpp
)
target_include_directories(roomwise_services PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(roomwise_services
  PUBLIC roomwise::allocator roomwise::planner roomwise::world roomwise::db roomwise::domain
  PRIVATE spdlog::spdlog absl::strings absl::str_format absl::time roomwise::warnings)
add_library(roomwise::services ALIAS roomwise_services)
