# The CLI's client side of the service: a session (remote sphcutd or embedded in-process),
# shared cut flags, printing. The sphcut executable links it when the server is built.
if(NOT TARGET sphcut_server_lib)
  return()
endif()
file(GLOB remote_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sphcut_remote STATIC ${remote_srcs})
target_include_directories(sphcut_remote PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sphcut_remote PUBLIC sphcut_server_lib sphcut_proto sphcut_io CLI11::CLI11 spdlog::spdlog)
