include(GoogleTest)
find_package(nlohmann_json REQUIRED)
# The proto <-> domain conversions of the API edge (api/convert.hpp).
add_executable(roomwise_api_convert_tests convert_test.cpp)
target_link_libraries(roomwise_api_convert_tests PRIVATE roomwise::api roomwise::warnings
  nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
gtest_discover_tests(roomwise_api_convert_tests PROPERTIES LABELS unit)
