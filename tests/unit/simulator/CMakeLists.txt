add_executable(roomwise_simulator_tests
  charging_station_test.cpp
  door_schedule_test.cpp
  proto_convert_test.cpp
  workload_test.cpp
)
target_link_libraries(roomwise_simulator_tests PRIVATE roomwise::sim_core GTest::gtest_main roomwise::warnings)
target_compile_definitions(roomwise_simulator_tests PRIVATE
  ROOMWISE_OFFICE_SCHEDULE="${PROJECT_SOURCE_DIR}/simulator/worlds/office/door_schedule.yaml")
include(GoogleTest)
gtest_discover_tests(roomwise_simulator_tests PROPERTIES LABELS unit)

add_executable(roomwise_flag_parser_tests flag_parser_test.cpp)
target_link_libraries(roomwise_flag_parser_tests PRIVATE roomwise::flags GTest::gtest_main
  roomwise::warnings)
gtest_discover_tests(roomwise_flag_parser_tests PROPERTIES LABELS unit)
