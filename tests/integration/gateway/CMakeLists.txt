# REST gateway integration tests: the same real ServerApp as tests/integration/api (its
# server_env fixture), spoken to over HTTP with cpp-httplib (label pg).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json REQUIRED)

add_executable(roomwise_gateway_tests gateway_test.cpp)
target_link_libraries(roomwise_gateway_tests PRIVATE roomwise_api_test_server PkgConfig::HTTPLIB
  nlohmann_json::nlohmann_json GTest::gmock roomwise::warnings)
add_test(NAME gateway_pg COMMAND roomwise_gateway_tests)
set_tests_properties(gateway_pg PROPERTIES LABELS pg TIMEOUT 120)
