add_library(roomwise_planner
  battery_model.cpp
  roadmap.cpp
  ompl_planner.cpp
  vertex_sight.cpp
)
target_include_directories(roomwise_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# OMPL stays PRIVATE: no OMPL header is reachable from the public headers (pimpl).
target_include_directories(roomwise_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(roomwise_planner
  PUBLIC roomwise::domain roomwise::world roomwise::service_ports absl::status absl::statusor
  PRIVATE roomwise::warnings absl::strings absl::str_format ${OMPL_LIBRARIES}
)
add_library(roomwise::planner ALIAS roomwise_planner)
