include(GoogleTest)
# roomwise-whatif's engine: determinism, accounting, decisions equal to the server's.
add_executable(roomwise_whatif_tests whatif_test.cpp tuner_test.cpp)
target_compile_definitions(roomwise_whatif_tests PRIVATE ROOMWISE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(roomwise_whatif_tests PRIVATE roomwise::whatif_core roomwise::warnings
  GTest::gtest GTest::gtest_main Threads::Threads)
gtest_discover_tests(roomwise_whatif_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
