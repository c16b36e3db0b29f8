add_executable(roomwise_gateway_route_tests route_test.cpp query_string_test.cpp)
target_link_libraries(roomwise_gateway_route_tests PRIVATE roomwise::gateway_route GTest::gtest_main
  roomwise::warnings)
include(GoogleTest)
gtest_discover_tests(roomwise_gateway_route_tests PROPERTIES LABELS unit)
