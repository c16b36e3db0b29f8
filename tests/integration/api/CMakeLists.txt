# gRPC API integration tests: one real ServerApp (embedded PostgreSQL) per executable, real
# stubs over TCP (label pg).
add_library(roomwise_api_test_server STATIC server_env.cpp)
target_include_directories(roomwise_api_test_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(roomwise_api_test_server
  PUBLIC roomwise::server_app GTest::gtest GTest::gmock gRPC::grpc++ Threads::Threads
  PRIVATE roomwise::warnings)

add_executable(roomwise_api_tests
  task_service_test.cpp
  environment_service_test.cpp
  weights_service_test.cpp
  robot_link_test.cpp
  restart_test.cpp
  sim_clock_test.cpp
)
target_link_libraries(roomwise_api_tests PRIVATE roomwise_api_test_server roomwise::warnings)
add_test(NAME api_pg COMMAND roomwise_api_tests)
set_tests_properties(api_pg PROPERTIES LABELS pg TIMEOUT 120)

# The expected dispatch policy's plans on Task (its own server: --dispatch-policy expected).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB_API REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json REQUIRED)
add_executable(roomwise_api_plan_tests dispatch_plan_test.cpp)
target_link_libraries(roomwise_api_plan_tests PRIVATE roomwise_api_test_server
  PkgConfig::HTTPLIB_API nlohmann_json::nlohmann_json roomwise::warnings)
add_test(NAME api_plan_pg COMMAND roomwise_api_plan_tests)
set_tests_properties(api_plan_pg PROPERTIES LABELS pg TIMEOUT 120)

# The active model's predictions over gRPC and REST (its own server: --predictor pooled).
add_executable(roomwise_api_prediction_tests door_predictions_test.cpp)
target_link_libraries(roomwise_api_prediction_tests PRIVATE roomwise_api_test_server
  PkgConfig::HTTPLIB_API nlohmann_json::nlohmann_json roomwise::warnings)
add_test(NAME api_prediction_pg COMMAND roomwise_api_prediction_tests)
set_tests_properties(api_prediction_pg PROPERTIES LABELS pg TIMEOUT 120)
