add_library(roomwise_allocator
  allocator.cpp
  chains.cpp
  cost_functions.cpp
  open_possibility_table.cpp
  allocator.hpp
  chains.hpp
  cost_functions.hpp
  decision.hpp
  open_possibility_table.hpp
  straight_line_estimator.hpp
)
target_include_directories(roomwise_allocator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(roomwise_allocator
  PUBLIC roomwise::domain absl::status
  PRIVATE roomwise::warnings absl::str_format)
add_library(roomwise::allocator ALIAS roomwise_allocator)
