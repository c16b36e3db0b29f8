add_library(roomwise_allocator
  allocator.cpp
  chains.cpp
  charging_kind.cpp
  cost_functions.cpp
  decision_context.cpp
  door_outlook.cpp
  execute_kind.cpp
  expected_cost.cpp
  fleet_assignment.cpp
  min_cost_assignment.cpp
  gather_kind.cpp
  open_possibility_table.cpp
  allocator.hpp
  chains.hpp
  cost_functions.hpp
  charging_kind.hpp
  decision.hpp
  decision_context.hpp
  door_outlook.hpp
  execute_kind.hpp
  expected_cost.hpp
  fleet_assignment.hpp
  min_cost_assignment.hpp
  gather_kind.hpp
  ranking.hpp
  task_kind.hpp
  open_possibility_table.hpp
  straight_line_estimator.hpp
)
target_include_directories(roomwise_allocator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(roomwise_allocator
  PUBLIC roomwise::domain absl::status absl::strings
  PRIVATE roomwise::warnings absl::str_format)
add_library(roomwise::allocator ALIAS roomwise_allocator)
