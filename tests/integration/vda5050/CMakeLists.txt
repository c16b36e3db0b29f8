add_test(NAME vda5050_e2e
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/vda5050_e2e.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
# Its own loopback ports 57100-57199 (server, simulator, broker, PostgreSQL, bridge metrics).
set_tests_properties(vda5050_e2e PROPERTIES LABELS e2e TIMEOUT 420 RUN_SERIAL TRUE)

add_test(NAME vda5050_broker_security
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/broker_security.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
# Loopback port 57110 (TLS broker with a password file).
set_tests_properties(vda5050_broker_security PROPERTIES LABELS e2e TIMEOUT 60)
