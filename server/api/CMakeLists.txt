find_package(OpenSSL REQUIRED)  # constant-time comparison in the request guard
add_library(roomwise_api
  convert.cpp
  task_service.cpp
  environment_service.cpp
  weights_service.cpp
  robot_link_service.cpp
  request_validation.cpp
  robot_message_validation.cpp
  robot_factsheet_convert.cpp
  request_guard.cpp
  guarded_services.cpp
)
target_include_directories(roomwise_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(roomwise_api
  PUBLIC roomwise::proto roomwise::security roomwise::services roomwise::service_ports
         roomwise::world roomwise::domain
  PRIVATE spdlog::spdlog absl::strings OpenSSL::Crypto roomwise::warnings)
add_library(roomwise::api ALIAS roomwise_api)
