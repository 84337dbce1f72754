# The science, one static library per layer. No gRPC, protobuf or CLI11 here.
# Sources are globbed per layer so that a layer under construction does not break the others.
function(sphcut_layer name dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(srcs)
    add_library(${name} STATIC ${srcs})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} PUBLIC ${ARGN})
    set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  else()  # a layer with headers only (or not yet written)
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()

sphcut_layer(sphcut_common common)
sphcut_layer(sphcut_io io sphcut_common Eigen3::Eigen nlohmann_json::nlohmann_json PNG::PNG
             ${HDF5_CXX_LIBRARIES} ${HDF5_C_LIBRARIES})
get_target_property(_io_type sphcut_io TYPE)
if(_io_type STREQUAL "INTERFACE_LIBRARY")
  target_include_directories(sphcut_io INTERFACE ${HDF5_INCLUDE_DIRS})
else()
  target_include_directories(sphcut_io PUBLIC ${HDF5_INCLUDE_DIRS})
endif()
sphcut_layer(sphcut_coeff coeff sphcut_common Eigen3::Eigen)
sphcut_layer(sphcut_milling milling sphcut_coeff sphcut_common Eigen3::Eigen)
sphcut_layer(sphcut_sph sph sphcut_common sphcut_io Eigen3::Eigen OpenMP::OpenMP_CXX spdlog::spdlog)
# sqrt must not set errno in the SPH pair loops: its error branch blocks `omp simd` vectorisation.
set_source_files_properties(sph/derivatives.cpp sph/renormalisation.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=fast")
# The estimates and update loops vectorise only without trapping math (their selects around divisions), and with
# no FMA contraction their AVX2/AVX-512 clones give the bits of the SSE2 path (GCC contracts C++ by
# default, and AVX-512F brings FMA).
set_source_files_properties(sph/leapfrog_estimates.cpp sph/leapfrog_update.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")

# Studies (run time against error, stability matrix) drive the other layers.
sphcut_layer(sphcut_study study sphcut_sph sphcut_milling sphcut_coeff sphcut_io sphcut_common)

add_library(sphcut_core INTERFACE)
target_link_libraries(sphcut_core INTERFACE sphcut_study sphcut_sph sphcut_milling sphcut_coeff sphcut_io
                      sphcut_common)
