# Hostile-input suite: one real ServerApp (embedded PostgreSQL, tests/integration/api's
# server_env) fed bad input over gRPC, the REST gateway and the RobotLink stream; each input must
# get its documented error, leave the tables as they were, and the server must keep serving
# (label pg: one server process, no other processes).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json REQUIRED)

add_executable(roomwise_hostile_tests
  hostile_fixture.cpp
  hostile_task_test.cpp
  hostile_environment_test.cpp
  hostile_robot_link_test.cpp
  hostile_wire_test.cpp
)
target_link_libraries(roomwise_hostile_tests PRIVATE roomwise_api_test_server PkgConfig::HTTPLIB
  nlohmann_json::nlohmann_json GTest::gmock roomwise::warnings)
add_test(NAME hostile_pg COMMAND roomwise_hostile_tests)
set_tests_properties(hostile_pg PROPERTIES LABELS pg TIMEOUT 240)
