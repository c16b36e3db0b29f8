add_executable(roomwise_vda5050_tests
  decoder_test.cpp
  door_sensor_map_test.cpp
  factsheet_test.cpp
  messages_test.cpp
  order_plan_test.cpp
  order_tracker_test.cpp
  simulated_vehicle_test.cpp
  topics_test.cpp
)
target_link_libraries(roomwise_vda5050_tests PRIVATE roomwise::vda5050 roomwise::vda5050_vehicle_core GTest::gtest_main roomwise::warnings)
include(GoogleTest)
gtest_discover_tests(roomwise_vda5050_tests PROPERTIES LABELS unit)
