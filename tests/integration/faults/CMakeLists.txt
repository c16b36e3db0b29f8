# Fault tests (label e2e): real server(s), simulator and agents on their own loopback ports
# against a throwaway PostgreSQL cluster each; every script ends with an audit of the tasks
# table. See docs/reliability.md.
add_executable(roomwise_health_probe health_probe.cpp)
target_link_libraries(roomwise_health_probe PRIVATE gRPC::grpc++ roomwise::warnings)

foreach(scenario server_crash db_outage two_servers lease_expiry cross_server)
  add_test(NAME faults_${scenario}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${scenario}.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(faults_${scenario} PROPERTIES LABELS e2e TIMEOUT 150 RUN_SERIAL TRUE)
endforeach()
