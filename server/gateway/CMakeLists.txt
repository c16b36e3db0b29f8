find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json REQUIRED)
find_package(OpenSSL REQUIRED)  # httplib's SSLServer (Debian builds cpp-httplib with OpenSSL)

# Pure route matching and query parsing (no HTTP or protobuf types), unit-tested on its own.
add_library(roomwise_gateway_route route.cpp query_string.cpp)
target_include_directories(roomwise_gateway_route PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(roomwise_gateway_route PRIVATE roomwise::warnings)
add_library(roomwise::gateway_route ALIAS roomwise_gateway_route)

add_library(roomwise_gateway
  gateway.cpp
  openapi.cpp
  http_server.cpp
  http_guard.cpp
)
target_link_libraries(roomwise_gateway
  PUBLIC roomwise::gateway_route roomwise::proto roomwise::security PkgConfig::HTTPLIB
  PRIVATE roomwise::domain
  PRIVATE nlohmann_json::nlohmann_json OpenSSL::SSL OpenSSL::Crypto roomwise::warnings)
add_library(roomwise::gateway ALIAS roomwise_gateway)
