# Generated protobuf code for every .proto under proto/shepherd/ (protocol, job specs,
# engine configuration and state, status events). One library: shepherd_proto.
file(GLOB SHEPHERD_PROTO_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shepherd/*.proto)
add_library(shepherd_proto STATIC ${SHEPHERD_PROTO_FILES})
target_link_libraries(shepherd_proto PUBLIC protobuf::libprotobuf)
target_include_directories(shepherd_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
protobuf_generate(TARGET shepherd_proto
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
add_subdirectory(wire)
add_subdirectory(json)
