include(GoogleTest)
add_executable(roomwise_app_tests
  config_test.cpp
  metrics_test.cpp
  sim_clock_start_test.cpp
  predictor_flag_test.cpp
)
target_link_libraries(roomwise_app_tests PRIVATE roomwise::server_app roomwise::warnings
  GTest::gtest GTest::gmock GTest::gtest_main)
gtest_discover_tests(roomwise_app_tests PROPERTIES LABELS unit)
