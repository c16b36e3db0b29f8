# Who may call what, and how often: the access policy (method -> roles), the users' bearer
# tokens (stored as SHA-256 digests) and the per-client token buckets. Pure: no gRPC, no HTTP,
# no files, no clock (time comes in as arguments); the API layer adapts requests to it.
find_package(OpenSSL REQUIRED)
add_library(roomwise_security
  access_policy.cpp
  token_store.cpp
  token_bucket.cpp
  rate_limiter.cpp
  request_authorizer.cpp
)
target_include_directories(roomwise_security PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(roomwise_security
  PUBLIC absl::status absl::statusor
  PRIVATE absl::strings yaml-cpp OpenSSL::Crypto roomwise::warnings)
add_library(roomwise::security ALIAS roomwise_security)
