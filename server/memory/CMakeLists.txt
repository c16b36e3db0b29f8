# In-memory implementations of the service ports (services/ports): unit tests and simulations
# without a database. Same semantics as the PostgreSQL ones (tests/contract).
add_library(roomwise_memory_stores
  memory_environment_store.cpp
  memory_measurement_store.cpp
  memory_task_store.cpp
  memory_weights_store.cpp
)
target_include_directories(roomwise_memory_stores PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(roomwise_memory_stores
  PUBLIC roomwise::service_ports roomwise::domain
  PRIVATE roomwise::warnings)
add_library(roomwise::memory_stores ALIAS roomwise_memory_stores)
