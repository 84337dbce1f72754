# Tests mirror the source tree. One GoogleTest executable per area, globbed, so a new test file
# needs no CMake edit. Labels: unit (default suite), integration (needs the server binary),
# validation (long physics runs, excluded from the default suite).
find_package(GTest REQUIRED)
include(GoogleTest)

set(SPHCUT_REFERENCE_DIR "${PROJECT_SOURCE_DIR}/../shared/reference" CACHE PATH "shared/reference data")

function(sphcut_test_area name dir label)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SPHCUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SPHCUT_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${dir}/")
endfunction()

sphcut_test_area(test_common unit/common unit sphcut_common)
sphcut_test_area(test_coeff unit/coeff unit sphcut_coeff)
sphcut_test_area(test_milling unit/milling unit sphcut_milling sphcut_io)
sphcut_test_area(test_io unit/io unit sphcut_io)
sphcut_test_area(test_sph unit/sph unit sphcut_sph)
sphcut_test_area(test_study unit/study unit sphcut_study)
sphcut_test_area(test_cli unit/cli unit sphcut_core nlohmann_json::nlohmann_json)
if(TARGET test_cli)
  add_dependencies(test_cli sphcut)  # the CLI tests run the built binary
endif()
sphcut_test_area(test_validation validation validation sphcut_core)
if(SPHCUT_BUILD_SERVER AND TARGET sphcut_server_lib)
  sphcut_test_area(test_integration integration integration sphcut_server_lib sphcut_core)
  add_dependencies(test_integration sphcutd sphcut)  # the integration tests start the built binaries
endif()

if(SPHCUT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
