# The public API (package sphcut.v1), compiled once into a library that server and client link.
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
file(GLOB proto_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sphcut/v1/*.proto)
if(NOT proto_files)
  return()
endif()
add_library(sphcut_proto STATIC ${proto_files})
target_link_libraries(sphcut_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
set(proto_out ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${proto_out})
target_include_directories(sphcut_proto PUBLIC ${proto_out})
get_target_property(grpc_cpp_plugin gRPC::grpc_cpp_plugin LOCATION)
protobuf_generate(TARGET sphcut_proto LANGUAGE cpp IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${proto_out})
protobuf_generate(TARGET sphcut_proto LANGUAGE grpc GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
                  PLUGIN "protoc-gen-grpc=${grpc_cpp_plugin}" IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${proto_out})
