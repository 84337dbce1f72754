# Benchmarks: each bench_*.cpp is its own executable under build/bin. They print timings;
# nothing here is asserted, and none of them runs under ctest.
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)  # core_round_trip.hpp's helper threads
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE sphcut_core benchmark::benchmark Threads::Threads)
endforeach()
