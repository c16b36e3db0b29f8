# libFuzzer targets (docs/reliability.md, "Fuzzing"). A project of its own so it can be built
# with clang while the product builds with g++: only the few libraries the targets reach are
# compiled here, with -fsanitize=fuzzer-no-link,address,undefined. Debian's protobuf, gRPC and
# yaml-cpp are g++-built against libstdc++, which clang++ also uses: they link as they are
# (uninstrumented).
#
#   cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14
#   ninja -C build-fuzz && tests/fuzz/run_fuzzers.sh build-fuzz 30
cmake_minimum_required(VERSION 3.25)
project(roomwise_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "tests/fuzz needs clang (libFuzzer), got ${CMAKE_CXX_COMPILER_ID} "
                      "${CMAKE_CXX_COMPILER}: pass -DCMAKE_CXX_COMPILER=clang++-14 "
                      "(scripts/install-deps installs clang-14 and libfuzzer-14-dev)")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

get_filename_component(ROOMWISE_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

# Every object of this project is instrumented for coverage, ASan and UBSan; UB aborts.
set(FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
               -fno-omit-frame-pointer -O1 -g)
add_compile_options(${FUZZ_FLAGS})
add_link_options(-fsanitize=address,undefined)

# The same warning target the product's components link (they expect roomwise::warnings).
add_library(roomwise_warnings INTERFACE)
target_compile_options(roomwise_warnings INTERFACE -Wall -Wextra -Wno-missing-field-initializers)
add_library(roomwise::warnings ALIAS roomwise_warnings)

find_package(Threads REQUIRED)
find_package(Protobuf CONFIG QUIET)
if(NOT Protobuf_FOUND)
  find_package(Protobuf REQUIRED)
endif()
find_package(gRPC CONFIG REQUIRED)
find_package(absl CONFIG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)

# The product's own components, from their own CMakeLists.
add_subdirectory(${ROOMWISE_ROOT}/proto proto)
add_subdirectory(${ROOMWISE_ROOT}/server/domain domain)
add_subdirectory(${ROOMWISE_ROOT}/server/world world)

# The gateway's translation only (Gateway::translate and the OpenAPI document it builds), not
# its HTTP server: cpp-httplib, TLS and the auth guard are not what these targets fuzz.
add_library(fuzz_gateway
  ${ROOMWISE_ROOT}/server/gateway/gateway.cpp
  ${ROOMWISE_ROOT}/server/gateway/openapi.cpp
  ${ROOMWISE_ROOT}/server/gateway/route.cpp
)
target_include_directories(fuzz_gateway PUBLIC ${ROOMWISE_ROOT}/server)
target_link_libraries(fuzz_gateway PUBLIC roomwise::proto PRIVATE nlohmann_json::nlohmann_json)

# The request checks and page tokens, without the services and database code around them.
add_library(fuzz_request_checks
  ${ROOMWISE_ROOT}/server/api/request_validation.cpp
  ${ROOMWISE_ROOT}/server/api/convert.cpp
  ${ROOMWISE_ROOT}/server/services/ports/page_token.cpp
  ${ROOMWISE_ROOT}/server/services/plan_board.cpp
)
target_include_directories(fuzz_request_checks PUBLIC ${ROOMWISE_ROOT}/server)
target_link_libraries(fuzz_request_checks
  PUBLIC roomwise::proto roomwise::domain absl::status absl::statusor
  PRIVATE absl::strings)

function(roomwise_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()

roomwise_fuzzer(gateway_translate_fuzzer fuzz_gateway fuzz_request_checks nlohmann_json::nlohmann_json)
roomwise_fuzzer(list_query_fuzzer fuzz_gateway fuzz_request_checks absl::strings)
roomwise_fuzzer(building_loader_fuzzer roomwise::world)
roomwise_fuzzer(pgm_fuzzer roomwise::world)
