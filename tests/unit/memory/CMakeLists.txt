include(GoogleTest)
# The TaskStore, MeasurementStore (with EnvironmentStore) and WeightsStore contract suites (tests/contract) on the in-memory stores.
add_executable(roomwise_memory_store_tests
  memory_measurement_store_test.cpp
  memory_task_store_test.cpp
  memory_weights_store_test.cpp
)
target_include_directories(roomwise_memory_store_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/contract)
target_link_libraries(roomwise_memory_store_tests PRIVATE roomwise::memory_stores roomwise::warnings
  GTest::gtest GTest::gtest_main Threads::Threads)
gtest_discover_tests(roomwise_memory_store_tests PROPERTIES LABELS unit)
