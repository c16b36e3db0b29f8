add_executable(roomwise_planner_tests
  battery_model_test.cpp
  roadmap_test.cpp
  planner_test.cpp
  vertex_sight_test.cpp
)
target_compile_definitions(roomwise_planner_tests PRIVATE
  ROOMWISE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../data"
  ROOMWISE_OFFICE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../simulator/worlds/office"
)
target_link_libraries(roomwise_planner_tests PRIVATE
  roomwise::planner roomwise::world roomwise::warnings GTest::gmock GTest::gtest_main Threads::Threads)
include(GoogleTest)
gtest_discover_tests(roomwise_planner_tests PROPERTIES LABELS unit)
