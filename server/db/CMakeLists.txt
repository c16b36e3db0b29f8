add_library(roomwise_db
  errors.cpp
  pg_text.cpp
  result.cpp
  connection.cpp
  connection_pool.cpp
  transaction.cpp
  embedded_postgres.cpp
  migrator.cpp
  building_repository.cpp
  task_repository.cpp
  change_listener.cpp
  measurement_repository.cpp
  environment_repository.cpp
  weights_repository.cpp
  sim_clock_repository.cpp
  experiment_repository.cpp
)
target_include_directories(roomwise_db PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(roomwise_db PUBLIC
  ROOMWISE_MIGRATIONS_DIR="${PROJECT_SOURCE_DIR}/migrations")
target_link_libraries(roomwise_db
  PUBLIC roomwise::domain roomwise::service_ports PostgreSQL::PostgreSQL absl::status absl::statusor
  PRIVATE roomwise::warnings absl::strings)
add_library(roomwise::db ALIAS roomwise_db)
