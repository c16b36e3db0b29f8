# Generated C++ for the API contract (proto/roomwise/v1) and the google.api annotations it uses.
# Debian ships google/api/{annotations,http}.proto in golang-github-gogo-googleapis-dev.
set(GOOGLEAPIS_DIR /usr/share/gocode/src/github.com/gogo/googleapis CACHE PATH
    "Folder holding google/api/annotations.proto")
if(NOT EXISTS ${GOOGLEAPIS_DIR}/google/api/annotations.proto)
  message(FATAL_ERROR "google/api/annotations.proto not found under ${GOOGLEAPIS_DIR}: "
                      "run scripts/install-deps (package golang-github-gogo-googleapis-dev)")
endif()

find_program(PROTOC protoc REQUIRED)
find_program(GRPC_CPP_PLUGIN grpc_cpp_plugin REQUIRED)

set(ROOMWISE_PROTOS common robot_link tasks environment weights simulation dashboard)
set(GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${GEN_DIR})

set(GEN_SRCS)
set(GEN_HDRS)

foreach(p annotations http)
  set(src ${GOOGLEAPIS_DIR}/google/api/${p}.proto)
  add_custom_command(
    OUTPUT ${GEN_DIR}/google/api/${p}.pb.cc ${GEN_DIR}/google/api/${p}.pb.h
    COMMAND ${PROTOC} -I${GOOGLEAPIS_DIR} --cpp_out=${GEN_DIR} ${src}
    DEPENDS ${src}
    COMMENT "protoc google/api/${p}.proto")
  list(APPEND GEN_SRCS ${GEN_DIR}/google/api/${p}.pb.cc)
endforeach()

foreach(p ${ROOMWISE_PROTOS})
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/roomwise/v1/${p}.proto)
  set(out ${GEN_DIR}/roomwise/v1/${p})
  add_custom_command(
    OUTPUT ${out}.pb.cc ${out}.pb.h ${out}.grpc.pb.cc ${out}.grpc.pb.h
    COMMAND ${PROTOC} -I${CMAKE_CURRENT_SOURCE_DIR} -I${GOOGLEAPIS_DIR}
            --cpp_out=${GEN_DIR} --grpc_out=${GEN_DIR}
            --plugin=protoc-gen-grpc=${GRPC_CPP_PLUGIN} ${src}
    DEPENDS ${src} ${CMAKE_CURRENT_SOURCE_DIR}/roomwise/v1/common.proto
    COMMENT "protoc roomwise/v1/${p}.proto")
  list(APPEND GEN_SRCS ${out}.pb.cc ${out}.grpc.pb.cc)
endforeach()

# A descriptor set of the whole API, for the REST gateway's route table and the OpenAPI document.
set(DESCRIPTOR_SET ${CMAKE_CURRENT_BINARY_DIR}/roomwise_v1.desc)
set(PROTO_FILES)
foreach(p ${ROOMWISE_PROTOS})
  list(APPEND PROTO_FILES ${CMAKE_CURRENT_SOURCE_DIR}/roomwise/v1/${p}.proto)
endforeach()
add_custom_command(
  OUTPUT ${DESCRIPTOR_SET}
  COMMAND ${PROTOC} -I${CMAKE_CURRENT_SOURCE_DIR} -I${GOOGLEAPIS_DIR} --include_imports
          --descriptor_set_out=${DESCRIPTOR_SET} ${PROTO_FILES}
  DEPENDS ${PROTO_FILES}
  COMMENT "protoc descriptor set")
add_custom_target(roomwise_descriptor_set DEPENDS ${DESCRIPTOR_SET})

add_library(roomwise_proto ${GEN_SRCS})
target_include_directories(roomwise_proto SYSTEM PUBLIC ${GEN_DIR})
target_link_libraries(roomwise_proto PUBLIC gRPC::grpc++ protobuf::libprotobuf)
add_library(roomwise::proto ALIAS roomwise_proto)
