# Python stubs of the sphcut.v1 API (Debian's python3-grpc-tools), generated at build time into
# <build>/client/python/gen, and the CAM example's test against a real sphcutd.
# Debian's interpreter first: its python3-grpcio / python3-grpc-tools are what we use.
find_program(SPHCUT_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SPHCUT_PYTHON)
  find_program(SPHCUT_PYTHON NAMES python3)
endif()
if(SPHCUT_PYTHON)
  execute_process(COMMAND ${SPHCUT_PYTHON} -c "import grpc_tools.protoc, grpc"
                  RESULT_VARIABLE have_grpc_tools OUTPUT_QUIET ERROR_QUIET)
endif()
if(NOT SPHCUT_PYTHON OR NOT have_grpc_tools EQUAL 0)
  message(STATUS "sphcut: python3 with grpcio + grpc_tools not found, skipping the Python example")
  return()
endif()
set(proto_dir ${PROJECT_SOURCE_DIR}/proto)
file(GLOB protos CONFIGURE_DEPENDS ${proto_dir}/sphcut/v1/*.proto)
set(gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(outputs "")
foreach(p ${protos})
  get_filename_component(stem ${p} NAME_WE)
  list(APPEND outputs ${gen}/sphcut/v1/${stem}_pb2.py ${gen}/sphcut/v1/${stem}_pb2_grpc.py)
endforeach()
add_custom_command(OUTPUT ${outputs}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
  COMMAND ${SPHCUT_PYTHON} -m grpc_tools.protoc -I${proto_dir} --python_out=${gen} --grpc_python_out=${gen} ${protos}
  DEPENDS ${protos}
  COMMENT "Python stubs for sphcut.v1")
add_custom_target(sphcut_python_stubs ALL DEPENDS ${outputs})

if(SPHCUT_BUILD_TESTS)
  enable_testing()  # this directory is configured before the top-level enable_testing()
  add_test(NAME python/cam_example
           COMMAND ${SPHCUT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_cam_example.py
                   --sphcutd $<TARGET_FILE:sphcutd> --stubs ${gen})
  set_tests_properties(python/cam_example PROPERTIES LABELS integration TIMEOUT 120)
endif()
