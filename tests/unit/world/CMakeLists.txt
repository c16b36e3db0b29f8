add_executable(roomwise_world_tests
  pgm_image_test.cpp
  occupancy_grid_test.cpp
  world_loader_test.cpp
)
target_compile_definitions(roomwise_world_tests PRIVATE
  ROOMWISE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../data"
  ROOMWISE_OFFICE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../simulator/worlds/office"
)
target_link_libraries(roomwise_world_tests PRIVATE roomwise::world roomwise::warnings GTest::gmock GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(roomwise_world_tests PROPERTIES LABELS unit)
