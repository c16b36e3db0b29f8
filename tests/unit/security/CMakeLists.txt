add_executable(roomwise_security_tests
  access_policy_test.cpp
  token_store_test.cpp
  token_bucket_test.cpp
  request_authorizer_test.cpp
)
target_link_libraries(roomwise_security_tests PRIVATE roomwise::security roomwise::proto
  GTest::gtest_main roomwise::warnings)
include(GoogleTest)
gtest_discover_tests(roomwise_security_tests PROPERTIES LABELS unit)
