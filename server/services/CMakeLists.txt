add_library(roomwise_services
  chain_result.cpp
  claim_reservations.cpp
  dispatcher.cpp
  fleet_board.cpp
  offer_claim.cpp
  plan_board.cpp
  snapshot_cache.cpp
  task_submission.cpp
  fleet_recorder.cpp
  recent_ids.cpp
  measurement_admission.cpp
  door_forecast.cpp
  robot_sessions.cpp
  housekeeping.cpp
)
target_include_directories(roomwise_services PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(roomwise_services
  PUBLIC roomwise::allocator roomwise::world roomwise::domain roomwise::service_ports
         prometheus-cpp::core
  PRIVATE spdlog::spdlog absl::strings absl::time absl::str_format roomwise::warnings)
add_library(roomwise::services ALIAS roomwise_services)
