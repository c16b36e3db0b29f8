# The interfaces the services own (ports): header-only, domain types only. The PostgreSQL
# repositories (db) and the OMPL planner implement them; docs/architecture.md.
add_library(roomwise_service_ports INTERFACE)
target_include_directories(roomwise_service_ports INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(roomwise_service_ports INTERFACE roomwise::domain absl::status absl::statusor)
add_library(roomwise::service_ports ALIAS roomwise_service_ports)
