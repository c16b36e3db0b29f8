include(GoogleTest)
add_executable(roomwise_services_tests
  claim_reservations_test.cpp
  dispatcher_test.cpp
  fleet_recorder_test.cpp
  housekeeping_test.cpp
  latency_histogram_test.cpp
  measurement_admission_test.cpp
  door_forecast_test.cpp
  plan_board_test.cpp
  recent_ids_test.cpp
  robot_sessions_test.cpp
  snapshot_cache_test.cpp
  task_submission_test.cpp
)
target_include_directories(roomwise_services_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/allocator)
target_link_libraries(roomwise_services_tests PRIVATE roomwise::services roomwise::memory_stores
  roomwise::warnings
  GTest::gtest GTest::gmock GTest::gtest_main Threads::Threads)
gtest_discover_tests(roomwise_services_tests PROPERTIES LABELS unit)

# Replaces the global operator new to count held bytes, so it runs in its own executable.
add_executable(roomwise_services_memory_tests fleet_recorder_memory_test.cpp)
target_include_directories(roomwise_services_memory_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/allocator)
target_link_libraries(roomwise_services_memory_tests PRIVATE roomwise::services roomwise::memory_stores
  roomwise::warnings GTest::gtest GTest::gtest_main Threads::Threads)
gtest_discover_tests(roomwise_services_memory_tests PROPERTIES LABELS unit)
