# PostgreSQL integration tests: one executable, one embedded cluster for all of it (label pg).
add_executable(roomwise_db_tests
  pg_fixture.cpp
  embedded_postgres_test.cpp
  connection_pool_test.cpp
  connection_test.cpp
  fleet_recorder_test.cpp
  migrator_test.cpp
  building_repository_test.cpp
  task_repository_test.cpp
  task_repository_contract_test.cpp
  change_listener_test.cpp
  measurement_store_contract_test.cpp
  measurement_repository_test.cpp
  environment_repository_test.cpp
  weights_store_contract_test.cpp
)
target_link_libraries(roomwise_db_tests PRIVATE roomwise::db roomwise::services roomwise::warnings GTest::gtest
  Threads::Threads)
add_test(NAME db_pg COMMAND roomwise_db_tests)
target_include_directories(roomwise_db_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/contract)
set_tests_properties(db_pg PROPERTIES LABELS pg TIMEOUT 300)
