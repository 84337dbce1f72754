# gRPC services, job queue, worker pool, store. Thin: protobuf <-> core types, scheduling, storage.
if(NOT TARGET sphcut_proto)
  return()
endif()
find_package(SQLite3 REQUIRED)
find_package(gRPC CONFIG REQUIRED)  # imported targets are directory-scoped: find again here

file(GLOB server_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM server_srcs ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(sphcut_server_lib STATIC ${server_srcs})
target_include_directories(sphcut_server_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sphcut_server_lib PUBLIC sphcut_proto sphcut_core gRPC::grpc++ gRPC::grpc++_reflection
                      SQLite::SQLite3 spdlog::spdlog nlohmann_json::nlohmann_json)

add_executable(sphcutd main.cpp)
target_link_libraries(sphcutd PRIVATE sphcut_server_lib sphcut_cli_numbers CLI11::CLI11)  # client/CMakeLists.txt

# Latency probe for cached predictions over loopback (a benchmark, not a test).
add_executable(sphcut_latency bench/prediction_latency.cpp)
target_link_libraries(sphcut_latency PRIVATE sphcut_proto CLI11::CLI11)
