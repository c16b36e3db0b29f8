add_library(roomwise_api
  convert.cpp
  task_service.cpp
  environment_service.cpp
  weights_service.cpp
  robot_link_service.cpp
)
target_include_directories(roomwise_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(roomwise_api
  PUBLIC roomwise::proto roomwise::services roomwise::db roomwise::world roomwise::domain
  PRIVATE spdlog::spdlog absl::strings roomwise::warnings)
add_library(roomwise::api ALIAS roomwise_api)
