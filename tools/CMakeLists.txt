add_executable(roomwise_status roomwise_status.cpp)
set_target_properties(roomwise_status PROPERTIES OUTPUT_NAME roomwise-status)
target_link_libraries(roomwise_status PRIVATE roomwise::proto roomwise::warnings)
