#include "server/material_service.hpp"

#include "server/material_convert.hpp"
#include "server/status_mapping.hpp"

namespace sphcut::server {

grpc::Status MaterialServiceImpl::ListMaterials(grpc::ServerContext*, const v1::ListMaterialsRequest*,
                                                v1::ListMaterialsResponse* out) {
  return guarded([&] {
    for (const auto& m : sph::material_library()) *out->add_materials() = to_proto_material(m);
  });
}

}  // namespace sphcut::server
