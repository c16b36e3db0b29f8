# Security test (label e2e): a real server with TLS, mutual TLS for robots, bearer tokens and
# a low rate limit; throwaway CA and certificates made with openssl at test time (never
# committed). See docs/security.md.
add_executable(roomwise_security_probe security_probe.cpp)
target_link_libraries(roomwise_security_probe PRIVATE roomwise::sim_common roomwise::proto
  roomwise::warnings)

add_test(NAME security_e2e
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/security.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(security_e2e PROPERTIES LABELS e2e TIMEOUT 150)
