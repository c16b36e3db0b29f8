# Helpers shared by the robot agent and the simulator (never by the server): ClockInfo applied
# to the core's domain::ScaledClock, the Building message converted to domain::BuildingMap, backoff,
# flags, shutdown, and the connection to the server (TLS, bearer token).
# Command-line flags (CLI11) with the ROOMWISE_* environment fallback: every binary but the
# server (app/config.cpp, which adds its YAML file) parses its flags with it.
add_library(roomwise_flags flags.cpp)
target_include_directories(roomwise_flags PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(roomwise_flags PUBLIC absl::status PRIVATE CLI11::CLI11 absl::strings
  roomwise::warnings)
add_library(roomwise::flags ALIAS roomwise_flags)

add_library(roomwise_sim_common
  fetch_building.cpp
  proto_convert.cpp
  server_connection.cpp
  shutdown.cpp
)
target_include_directories(roomwise_sim_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(roomwise_sim_common
  PUBLIC roomwise::domain roomwise::proto roomwise::flags absl::status absl::statusor absl::strings
  PRIVATE roomwise::warnings Threads::Threads spdlog::spdlog)
add_library(roomwise::sim_common ALIAS roomwise_sim_common)
