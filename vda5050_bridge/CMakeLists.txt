# The VDA 5050 2.1.0 bridge (docs/vda5050.md): a pure library for the protocol mapping, the
# roomwise-vda5050 bridge and the roomwise-vda5050-vehicle simulated vehicle.
find_package(PahoMqttCpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_path(VALIJSON_INCLUDE_DIR valijson/validator.hpp REQUIRED)

set(schema_names order instantActions state visualization connection factsheet)
set(schema_files)
foreach(name ${schema_names})
  list(APPEND schema_files ${CMAKE_CURRENT_SOURCE_DIR}/schemas/${name}.schema)
endforeach()
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_schemas.cpp)
add_custom_command(OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DSCHEMA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/schemas -DOUT=${embedded}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_schemas.cmake
  DEPENDS ${schema_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_schemas.cmake
  COMMENT "Embedding the VDA 5050 schemas")

add_library(roomwise_vda5050
  door_actions.cpp
  door_sensor_map.cpp
  factsheet_proto.cpp
  message_counter.cpp
  message_decoder.cpp
  messages.cpp
  order_plan.cpp
  order_tracker.cpp
  schema_validator.cpp
  topics.cpp
  wire_time.cpp
  ${embedded}
)
target_include_directories(roomwise_vda5050 PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(roomwise_vda5050 SYSTEM PRIVATE ${VALIJSON_INCLUDE_DIR})
target_link_libraries(roomwise_vda5050
  PUBLIC roomwise::agent_core nlohmann_json::nlohmann_json absl::status absl::statusor absl::strings absl::time
  PRIVATE yaml-cpp prometheus-cpp::core roomwise::warnings)
add_library(roomwise::vda5050 ALIAS roomwise_vda5050)

# The MQTT adapter (Paho), shared by the bridge and the simulated vehicle.
add_library(roomwise_vda5050_mqtt broker_flags.cpp message_publisher.cpp mqtt_client.cpp)
target_include_directories(roomwise_vda5050_mqtt PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(roomwise_vda5050_mqtt
  PUBLIC roomwise::vda5050 roomwise::sim_common
  PRIVATE PahoMqttCpp::paho-mqttpp3 spdlog::spdlog roomwise::warnings)
add_library(roomwise::vda5050_mqtt ALIAS roomwise_vda5050_mqtt)

find_package(PkgConfig REQUIRED)
pkg_check_modules(VDA_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(OpenSSL REQUIRED)
add_executable(roomwise_vda5050_bridge main.cpp sensor_link.cpp vehicle_link.cpp)
set_target_properties(roomwise_vda5050_bridge PROPERTIES OUTPUT_NAME roomwise-vda5050)
target_link_libraries(roomwise_vda5050_bridge PRIVATE roomwise::vda5050_mqtt roomwise::vda5050 roomwise::sim_common
  roomwise::proto PkgConfig::VDA_HTTPLIB OpenSSL::SSL yaml-cpp spdlog::spdlog Threads::Threads roomwise::warnings)

# The simulated VDA 5050 vehicle: a pure core (unit-tested) and the binary.
add_library(roomwise_vda5050_vehicle_core vehicle/simulated_vehicle.cpp)
target_include_directories(roomwise_vda5050_vehicle_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(roomwise_vda5050_vehicle_core PUBLIC roomwise::vda5050 roomwise::agent_core PRIVATE roomwise::warnings)
add_library(roomwise::vda5050_vehicle_core ALIAS roomwise_vda5050_vehicle_core)

add_executable(roomwise_vda5050_vehicle vehicle/main.cpp)
set_target_properties(roomwise_vda5050_vehicle PROPERTIES OUTPUT_NAME roomwise-vda5050-vehicle)
target_link_libraries(roomwise_vda5050_vehicle PRIVATE roomwise::vda5050_vehicle_core roomwise::vda5050_mqtt
  roomwise::sim_common roomwise::proto spdlog::spdlog Threads::Threads roomwise::warnings)

add_executable(roomwise_vda5050_validate validate_capture.cpp)
set_target_properties(roomwise_vda5050_validate PROPERTIES OUTPUT_NAME roomwise-vda5050-validate)
target_link_libraries(roomwise_vda5050_validate PRIVATE roomwise::vda5050 roomwise::warnings)
