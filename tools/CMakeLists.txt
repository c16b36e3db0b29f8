add_executable(roomwise_status roomwise_status.cpp)
set_target_properties(roomwise_status PROPERTIES OUTPUT_NAME roomwise-status)
target_link_libraries(roomwise_status PRIVATE roomwise::proto roomwise::warnings)

find_package(nlohmann_json REQUIRED)
add_executable(roomwise_eval_metrics roomwise_eval_metrics.cpp)
set_target_properties(roomwise_eval_metrics PROPERTIES OUTPUT_NAME roomwise-eval-metrics)
target_link_libraries(roomwise_eval_metrics PRIVATE roomwise::proto roomwise::db
  nlohmann_json::nlohmann_json roomwise::warnings)
