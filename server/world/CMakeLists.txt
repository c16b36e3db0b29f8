add_library(roomwise_world
  collision_grid.cpp
  pgm_image.cpp
  map_file.cpp
  world.cpp
)
target_include_directories(roomwise_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(roomwise_world
  PUBLIC roomwise::domain absl::status absl::statusor
  PRIVATE roomwise::warnings absl::strings absl::str_format yaml-cpp
)
add_library(roomwise::world ALIAS roomwise_world)
