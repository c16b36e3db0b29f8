# The interfaces the services own (ports): domain types only, plus what every implementation
# shares (the errors a store throws, the page-token format). The PostgreSQL repositories (db),
# the in-memory stores (memory) and the OMPL planner implement them; docs/architecture.md.
add_library(roomwise_service_ports
  page_token.cpp
  store_errors.cpp
)
target_include_directories(roomwise_service_ports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(roomwise_service_ports
  PUBLIC roomwise::domain absl::status absl::statusor
  PRIVATE absl::strings roomwise::warnings)
add_library(roomwise::service_ports ALIAS roomwise_service_ports)
