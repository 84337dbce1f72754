# The `sphcut` CLI: one subcommand per file (client/commands/*.cpp), each registering itself.
if(SPHCUT_BUILD_SERVER)
  if(SPHCUT_BUILD_TESTS)
    enable_testing()  # client/ is configured before the top-level enable_testing(): python test
  endif()
  add_subdirectory(remote)  # sphcut_remote: --server / embedded service session
  add_subdirectory(python)  # CAM example: Python stubs generated at build time, and its test
endif()
# Decimal-only number flags, shared with sphcutd's options.
add_library(sphcut_cli_numbers STATIC ${CMAKE_CURRENT_SOURCE_DIR}/decimal_options.cpp)
target_include_directories(sphcut_cli_numbers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sphcut_cli_numbers PUBLIC sphcut_common CLI11::CLI11)
file(GLOB client_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
list(REMOVE_ITEM client_srcs ${CMAKE_CURRENT_SOURCE_DIR}/decimal_options.cpp)
add_executable(sphcut ${client_srcs})
target_include_directories(sphcut PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sphcut PRIVATE sphcut_core sphcut_cli_numbers CLI11::CLI11 nlohmann_json::nlohmann_json
                      spdlog::spdlog)
if(SPHCUT_BUILD_SERVER AND TARGET sphcut_remote)
  target_link_libraries(sphcut PRIVATE sphcut_remote)
  target_compile_definitions(sphcut PRIVATE SPHCUT_HAVE_REMOTE=1)
endif()
