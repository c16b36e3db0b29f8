# The simulator (docs/simulator.md): a pure core for tests and the roomwise-sim binary.
add_subdirectory(common)

add_library(roomwise_sim_core
  charging_station.cpp
  door_schedule.cpp
  door_simulator.cpp
  ground_truth.cpp
  workload.cpp
)
target_include_directories(roomwise_sim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(roomwise_sim_core
  PUBLIC roomwise::sim_common absl::status absl::statusor
  PRIVATE yaml-cpp roomwise::warnings)
add_library(roomwise::sim_core ALIAS roomwise_sim_core)

add_executable(roomwise_sim main.cpp sim_services.cpp)
set_target_properties(roomwise_sim PROPERTIES OUTPUT_NAME roomwise-sim)
target_link_libraries(roomwise_sim PRIVATE roomwise::sim_core roomwise::sim_common roomwise::proto
  spdlog::spdlog Threads::Threads roomwise::warnings)
add_subdirectory(whatif)
