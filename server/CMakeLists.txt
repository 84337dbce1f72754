# gRPC services, job queue, worker pool, store. Thin: protobuf <-> core types, scheduling, storage.
if(NOT TARGET sphcut_proto)
  return()
endif()
