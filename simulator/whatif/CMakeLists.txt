# roomwise-whatif (docs/evaluation.md, "Fast engine"): the production decision code (Dispatcher,
# allocator, OMPL planner, predictor, in-memory stores) with the agent's robot core and the
# simulator's doors, stations and workload on one virtual clock. The engine is a library so the
# tests reach it.
find_package(nlohmann_json REQUIRED)
add_library(roomwise_whatif_core
  oracle_rows.cpp
  fleet_simulation.cpp
  scenario.cpp
  strategy.cpp
  tuner.cpp
)
target_include_directories(roomwise_whatif_core PUBLIC ${PROJECT_SOURCE_DIR}/simulator)
target_link_libraries(roomwise_whatif_core
  PUBLIC roomwise::services roomwise::memory_stores roomwise::planner roomwise::allocator
         roomwise::prediction roomwise::world roomwise::agent_core
         roomwise::sim_core roomwise::eval_results
  PRIVATE absl::strings roomwise::warnings)
add_library(roomwise::whatif_core ALIAS roomwise_whatif_core)

add_executable(roomwise_whatif main.cpp)
set_target_properties(roomwise_whatif PROPERTIES OUTPUT_NAME roomwise-whatif)
target_link_libraries(roomwise_whatif PRIVATE roomwise::whatif_core absl::str_format
  spdlog::spdlog roomwise::warnings)
