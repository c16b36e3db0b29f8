include(GoogleTest)
find_package(nlohmann_json REQUIRED)
# The proto <-> domain conversions of the API edge (api/convert.hpp).
add_executable(roomwise_api_convert_tests convert_test.cpp robot_factsheet_convert_test.cpp)
target_link_libraries(roomwise_api_convert_tests PRIVATE roomwise::api roomwise::warnings
  nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
gtest_discover_tests(roomwise_api_convert_tests PROPERTIES LABELS unit)

# The API edge's mapping of store exceptions (api::guarded): the ports' error types only; api
# links no database library.
add_executable(roomwise_api_guard_tests guarded_test.cpp)
target_link_libraries(roomwise_api_guard_tests PRIVATE roomwise::api roomwise::warnings
  GTest::gtest GTest::gtest_main)
gtest_discover_tests(roomwise_api_guard_tests PROPERTIES LABELS unit)
