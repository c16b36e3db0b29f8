add_library(roomwise_domain
  clock.cpp
  clearance_map.cpp
  corridor_points.cpp
  occupancy_grid.cpp
  task.cpp
  fleet_state.cpp
)
target_include_directories(roomwise_domain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(roomwise_domain PRIVATE roomwise::warnings)
add_library(roomwise::domain ALIAS roomwise_domain)
